# libFuzzer targets (CURVAO_FUZZ=ON, clang; run by .ci/fuzz.sh). Each is one
# source beside its seed corpus (corpus/<target>/) and dictionary
# (<target>.dict). The wings they link are compiled with the fuzzer's
# coverage and ASan+UBSan by the top CMakeLists.txt.

# curvao_fuzzer(NAME SOURCES ... LINKS ... [LINK_OPTIONS ...])
function(curvao_fuzzer name)
  cmake_parse_arguments(A "" "" "SOURCES;LINKS;LINK_OPTIONS" ${ARGN})
  add_executable(${name} ${A_SOURCES})
  target_link_libraries(${name} PRIVATE ${A_LINKS})
  target_compile_options(${name} PRIVATE ${CURVAO_C_WARNINGS})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer ${A_LINK_OPTIONS})
endfunction()

# Scene JSON text -> scene -> freed. Meshes never reach assimp: the scene
# wing's call to mesh_load is redirected at link time (--wrap) to a stub in
# fuzz_scene.c that appends one small tetrahedron, so mesh objects take the
# success path (fit, transform) without file I/O; src/ is untouched.
curvao_fuzzer(fuzz_scene SOURCES fuzz_scene.c LINKS curvao_scene
              LINK_OPTIONS -Wl,--wrap=mesh_load)

# Method specs ("hbao:dirs=8,steps=6") through pipe_parse_method, and single
# knob values through the library's cao_knob_set.
curvao_fuzzer(fuzz_method_spec SOURCES fuzz_method_spec.c
              LINKS curvao_pipeline curvao::curvao)
