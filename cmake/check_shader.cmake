# check_shader.cmake - validates one pass exactly as glh.c assembles it:
# "#version 450 core", the variant's #defines, then the file with its
# #include "x" lines expanded (includes of includes too), each include looked up in DIRS in
# order (the library's shaders/ao, and for the tools shaders/tools first).
#   cmake -DSRC=pass.frag -DDIRS="dir1|dir2" -DDEFINES="A=1,B=2" -DOUT=x.frag
#         -DVALIDATOR=glslangValidator -P check_shader.cmake
set(text "#version 450 core\n")
string(REPLACE "," ";" DEFINES "${DEFINES}")
string(REPLACE "|" ";" DIRS "${DIRS}")
foreach(d IN LISTS DEFINES)
  string(REPLACE "=" " " d "${d}")
  string(APPEND text "#define ${d}\n")
endforeach()
file(READ "${SRC}" src)
# Includes that include are expanded in rounds, as glh.c does (at most 4).
foreach(round RANGE 3)
string(REGEX MATCHALL "#include \"[^\"]+\"" incs "${src}")
foreach(inc IN LISTS incs)
  string(REGEX REPLACE "#include \"([^\"]+)\"" "\\1" name "${inc}")
  set(found "")
  foreach(dir IN LISTS DIRS)
    if(NOT found AND EXISTS "${dir}/${name}")
      set(found "${dir}/${name}")
    endif()
  endforeach()
  if(NOT found)
    message(FATAL_ERROR "shader check failed: ${SRC}: unknown include \"${name}\"")
  endif()
  file(READ "${found}" inc_text)
  string(REPLACE "${inc}" "${inc_text}" src "${src}")
endforeach()
endforeach()
string(APPEND text "${src}")
file(WRITE "${OUT}" "${text}")
execute_process(COMMAND "${VALIDATOR}" "${OUT}" RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "shader check failed: ${SRC} (${DEFINES})\n${out}")
endif()
file(WRITE "${OUT}.ok" "ok\n")
