# curvao_shaders.cmake - build-time shader handling shared by the library and
# the tools:
#   curvao_check_shaders(TARGET name DIRS d1 d2 FILES a.frag ... VARIANTS
#                        "file|DEF=V,DEF=V" ...)
#     validates each pass (and each listed variant) with glslangValidator
#     exactly as glh.c assembles it; the target is a stamp that fails to build
#     when a shader does not compile.
#   curvao_embed_shaders(OUT file.c FUNC name FILES f1 f2 ...)
#     turns files into one C source with `const char *FUNC(const char *name)`.
find_program(GLSLANG_VALIDATOR glslangValidator REQUIRED)
set(CURVAO_SHADER_SCRIPTS ${CMAKE_CURRENT_LIST_DIR})

function(curvao_check_shaders)
  cmake_parse_arguments(A "" "TARGET" "DIRS;FILES;VARIANTS;DEPENDS" ${ARGN})
  string(REPLACE ";" "|" dirs "${A_DIRS}")
  set(stamps "")
  set(checks "")
  foreach(f IN LISTS A_FILES)
    list(APPEND checks "${f}|")
  endforeach()
  list(APPEND checks ${A_VARIANTS})
  set(i 0)
  foreach(v IN LISTS checks)
    string(FIND "${v}" "|" bar)
    string(SUBSTRING "${v}" 0 ${bar} path)
    math(EXPR bar "${bar} + 1")
    string(SUBSTRING "${v}" ${bar} -1 defs)
    get_filename_component(name ${path} NAME_WE)
    get_filename_component(ext ${path} EXT)
    set(out ${CMAKE_BINARY_DIR}/shader_check/${A_TARGET}/${name}.v${i}${ext})
    add_custom_command(
      OUTPUT ${out}.ok
      COMMAND ${CMAKE_COMMAND} -DSRC=${path} "-DDIRS=${dirs}" "-DDEFINES=${defs}"
              -DOUT=${out} -DVALIDATOR=${GLSLANG_VALIDATOR}
              -P ${CURVAO_SHADER_SCRIPTS}/check_shader.cmake
      DEPENDS ${A_DEPENDS} ${CURVAO_SHADER_SCRIPTS}/check_shader.cmake
      COMMENT "glslangValidator ${name}${ext} ${defs}" VERBATIM)
    list(APPEND stamps ${out}.ok)
    math(EXPR i "${i} + 1")
  endforeach()
  add_custom_target(${A_TARGET} ALL DEPENDS ${stamps})
endfunction()

function(curvao_embed_shaders)
  cmake_parse_arguments(A "" "OUT;FUNC" "FILES" ${ARGN})
  add_custom_command(
    OUTPUT ${A_OUT}
    COMMAND ${CMAKE_COMMAND} -DOUT=${A_OUT} -DFUNC=${A_FUNC} "-DFILES=${A_FILES}"
            -P ${CURVAO_SHADER_SCRIPTS}/embed_shaders.cmake
    DEPENDS ${A_FILES} ${CURVAO_SHADER_SCRIPTS}/embed_shaders.cmake
    COMMENT "Embedding shaders as ${A_FUNC}()" VERBATIM)
  set_source_files_properties(${A_OUT} PROPERTIES COMPILE_OPTIONS "-Wno-conversion")
endfunction()
