# Tests: one cmocka executable per file, run by ctest. GL tests run on Mesa
# (EGL surfaceless) where there is no GPU.
find_package(cmocka REQUIRED)

# What every test runs with: the downloaded meshes and a reference cache of
# the build's own. The scripted tests (bash, gnuplot beside curvao) get the
# same, less what sanitizer builds add for the unit tests below.
set(CURVAO_TEST_ENV "CURVAO_ASSET_DIR=${CURVAO_ASSET_DIR}"
    "CURVAO_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
    "CURVAO_CACHE_DIR=${CMAKE_BINARY_DIR}/test-cache")
# The unit tests run with Mesa's shader cache off: the compiler's warnings
# (which the tools' GL debug callback records as errors) come only from a
# real compile, so a warm cache would hide what a fresh machine reports (an
# uninitialised variable in crease_classify.frag did).
set(CURVAO_FRESH_SHADERS "MESA_SHADER_CACHE_DISABLE=true")
set(CURVAO_SCRIPT_ENV ${CURVAO_TEST_ENV})
if(CURVAO_SANITIZE)
  # Mesa leaks a few allocations per context (OSMesa, and llvmpipe inside
  # swrast_dri.so). eglTerminate unloads swrast_dri.so before the leak check,
  # so its frames cannot be named and no suppression matches them; preloading
  # it keeps it mapped. The ASan runtime differs per compiler: GCC's is a
  # shared libasan.so that must come first in the initial library list, so it
  # is preloaded ahead of swrast_dri.so; clang links its own runtime
  # statically into every executable (`clang -print-file-name=libasan.so`
  # names GCC's, and a second runtime aborts with "incompatible ASan
  # runtimes"), so only swrast_dri.so is preloaded.
  find_file(CURVAO_MESA_SWRAST swrast_dri.so
            PATHS /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/dri /usr/lib/dri NO_DEFAULT_PATH)
  set(CURVAO_ASAN_PRELOAD "")
  if(CMAKE_C_COMPILER_ID STREQUAL "GNU")
    execute_process(COMMAND ${CMAKE_C_COMPILER} -print-file-name=libasan.so
                    OUTPUT_VARIABLE CURVAO_ASAN_RUNTIME OUTPUT_STRIP_TRAILING_WHITESPACE)
    if(EXISTS "${CURVAO_ASAN_RUNTIME}")
      set(CURVAO_ASAN_PRELOAD "${CURVAO_ASAN_RUNTIME} ")
    else()
      set(CURVAO_MESA_SWRAST OFF) # swrast first would refuse to start ASan
    endif()
  elseif(NOT CMAKE_C_COMPILER_ID MATCHES "Clang")
    set(CURVAO_MESA_SWRAST OFF) # an unknown runtime: no preload
  endif()
  list(APPEND CURVAO_TEST_ENV
       "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp")
  if(CURVAO_MESA_SWRAST)
    list(APPEND CURVAO_TEST_ENV
         "LD_PRELOAD=${CURVAO_ASAN_PRELOAD}${CURVAO_MESA_SWRAST}")
  endif()
  # The preload would put bash and gnuplot under LeakSanitizer too: scripted
  # tests check memory errors, not leaks (the unit tests check those).
  list(APPEND CURVAO_SCRIPT_ENV "ASAN_OPTIONS=detect_leaks=0")
endif()

# The harness sees what the tools see: the public header, the GL layer and
# the wings (it links them all through the bench wing). support/synth.c: the
# closed forms and ray-cast G-buffers of the oracle's tests (no GL);
# support/ref_fixtures.c: what the reference tracer's tests share;
# support/vcurv_meshes.c: the per-vertex curvature tests' meshes;
# support/viewer_fixture.c: the viewer tests' scene, X check and picture
# comparison.
add_library(curvao_test_harness STATIC support/harness.c support/synth.c
            support/ref_fixtures.c support/vcurv_meshes.c
            support/viewer_fixture.c)
target_link_libraries(curvao_test_harness PUBLIC curvao_bench curvao_reference
                      curvao_gl_api ${CMOCKA_LIBRARIES})
target_include_directories(curvao_test_harness PUBLIC ${CMOCKA_INCLUDE_DIR}
                           ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_compile_options(curvao_test_harness PRIVATE ${CURVAO_C_WARNINGS})

function(curvao_test name)
  add_executable(${name} ${name}.c)
  target_link_libraries(${name} PRIVATE curvao_test_harness)
  target_compile_options(${name} PRIVATE ${CURVAO_C_WARNINGS})
  target_compile_definitions(${name} PRIVATE CURVAO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES TIMEOUT 600
    ENVIRONMENT "${CURVAO_TEST_ENV};${CURVAO_FRESH_SHADERS}")
endfunction()

foreach(t test_math_models test_math_estimator test_closed_forms test_vcurv
          test_vcurv_smooth test_vcurv_weld test_reference_ao
          test_reference_io test_gbuffer test_scene_errors test_hostile_scene
          test_curvature_gpu_shapes
          test_curvature_gpu_oracle test_vertex_source test_ssao test_resources
          test_stiff test_bench_metrics test_bench_temporal test_sample
          test_curv test_curv_wedge test_hostile_outputs test_scene_path
          test_scene_path_frames
          test_noise test_depth_kinds test_ortho test_depth_only test_halfres
          test_bench_failures test_crease_mask test_depth_mip
          test_depth_mip_radius test_set_radius test_footprint
          test_contact_horizon test_crease_bend test_thin_occluder
          test_curv_motion test_overhang)
  curvao_test(${t})
endforeach()
# A method that fails inside a bench scene: the failure comes from the
# library, reached through this link-time seam (the test's header comment).
target_link_options(test_bench_failures PRIVATE -Wl,--wrap=pipe_create_ao)

# The library's contract as an application sees it: like the sample, the
# public header and the library alone (its own EGL context and G-buffer),
# no include path into src/tools, src/gl or the harness. What the API tests
# share (support/api) is built the same way and exports only its folder.
find_package(OpenGL REQUIRED COMPONENTS OpenGL EGL)
add_library(curvao_api_fixture STATIC support/api/api_fixture.c)
target_link_libraries(curvao_api_fixture PUBLIC curvao::curvao OpenGL::OpenGL
                      OpenGL::EGL ${CMOCKA_LIBRARIES} m)
target_include_directories(curvao_api_fixture PUBLIC ${CMOCKA_INCLUDE_DIR}
                           ${CMAKE_CURRENT_SOURCE_DIR}/support/api)
target_compile_definitions(curvao_api_fixture PUBLIC GL_GLEXT_PROTOTYPES)
target_compile_options(curvao_api_fixture PRIVATE ${CURVAO_C_WARNINGS})
foreach(t test_api test_api_render)
  add_executable(${t} ${t}.c)
  target_link_libraries(${t} PRIVATE curvao_api_fixture)
  target_compile_options(${t} PRIVATE ${CURVAO_C_WARNINGS})
  add_test(NAME ${t} COMMAND ${t})
  set_tests_properties(${t} PROPERTIES TIMEOUT 600
    ENVIRONMENT "${CURVAO_TEST_ENV};${CURVAO_FRESH_SHADERS}")
endforeach()

# The floor plan, enforced: each rule_* test builds a file that breaks one
# rule and must fail (tests/rules/CMakeLists.txt).
if(CURVAO_BUILD_TOOLS)
  add_subdirectory(rules)
endif()

foreach(t test_scene_errors test_hostile_scene test_scene_path)
  if(TARGET ${t} AND TARGET curvao_cli)
    target_compile_definitions(${t} PRIVATE CURVAO_CLI_PATH="$<TARGET_FILE:curvao_cli>")
    add_dependencies(${t} curvao_cli)
  endif()
endforeach()

if(TARGET test_hostile_outputs AND TARGET curvao_cli)
  target_compile_definitions(test_hostile_outputs PRIVATE CURVAO_CLI_PATH="$<TARGET_FILE:curvao_cli>")
  add_dependencies(test_hostile_outputs curvao_cli)
endif()

# The benchmark end to end (quick mode, one scene).
if(TARGET curvao_cli)
  add_test(NAME bench_smoke COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/bench_smoke.sh
           $<TARGET_FILE:curvao_cli> ${PROJECT_SOURCE_DIR})
  set_tests_properties(bench_smoke PROPERTIES TIMEOUT 900
    ENVIRONMENT "${CURVAO_SCRIPT_ENV}")
endif()

# The path suite end to end, its figures recomputed from its files by an
# independent script (numpy).
if(TARGET curvao_cli)
  add_test(NAME path_suite COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/path_suite.sh
           $<TARGET_FILE:curvao_cli> ${PROJECT_SOURCE_DIR})
  set_tests_properties(path_suite PROPERTIES TIMEOUT 900
    ENVIRONMENT "${CURVAO_SCRIPT_ENV}")
endif()

# The integration samples (built against the public header alone) run and
# their AO images have the expected content.
if(TARGET curvao_sample AND TARGET test_sample)
  target_compile_definitions(test_sample PRIVATE CURVAO_SAMPLE_PATH="$<TARGET_FILE:curvao_sample>"
    CURVAO_DEPTH_ONLY_SAMPLE_PATH="$<TARGET_FILE:curvao_depth_only_sample>")
  add_dependencies(test_sample curvao_sample curvao_depth_only_sample)
endif()

# The installed package: find_package(curvao) builds and runs the sample.
# (Not in sanitizer builds: an instrumented static library needs the
# sanitizer runtime in whatever links it.)
if(NOT CURVAO_SANITIZE)
  add_test(NAME install_consumer COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install_consumer.sh
           ${CMAKE_BINARY_DIR} ${PROJECT_SOURCE_DIR})
  set_tests_properties(install_consumer PROPERTIES TIMEOUT 300)
endif()

# The viewer under Xvfb (skipped with a message where no X server starts).
if(TARGET curvao_viewer AND TARGET curvao_cli)
  foreach(t test_viewer test_viewer_display)
    curvao_test(${t})
    target_compile_definitions(${t} PRIVATE CURVAO_CLI_PATH="$<TARGET_FILE:curvao_cli>")
    add_dependencies(${t} curvao_cli)
    # The xdotool sessions time their input by sleeps, and the viewer's
    # first frame compiles every program: from a cold shader cache it
    # missed the divider drag. The programs' compiles are the unit tests'.
    # RESOURCE_LOCK: two xvfb-run -a started together can pick the same
    # free display and one fails to open it (seen under ctest -j2).
    set_tests_properties(${t} PROPERTIES SKIP_RETURN_CODE 77
      ENVIRONMENT "${CURVAO_TEST_ENV}" RESOURCE_LOCK xvfb)
  endforeach()
endif()
