cmake_minimum_required(VERSION 3.20)
project(curvao VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "Curvature-based screen-space ambient occlusion, its peers and a ray-traced reference")

set(CURVAO_TOP_LEVEL OFF)
if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
  set(CURVAO_TOP_LEVEL ON)
endif()
option(CURVAO_BUILD_TOOLS "Build the curvao CLI (render, reference, bench)" ${CURVAO_TOP_LEVEL})
option(CURVAO_BUILD_TESTS "Build the tests" ${CURVAO_TOP_LEVEL})
option(CURVAO_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(CURVAO_FUZZ "Build the libFuzzer targets (fuzz/; clang only, ASan+UBSan)" OFF)

set(CMAKE_C_STANDARD 11)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)
set(CMAKE_CXX_STANDARD 17)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

# POSIX interfaces (clock_gettime, pthreads, getopt_long) under -std=c11.
add_compile_definitions(_GNU_SOURCE)
set(CURVAO_WARNINGS -Wall -Wextra -Werror)
set(CURVAO_C_WARNINGS ${CURVAO_WARNINGS} -Wconversion -Wno-sign-conversion)
if(CURVAO_SANITIZE)
  # Undefined behaviour aborts the test that hits it instead of scrolling past.
  # float-cast-overflow (a float -> int conversion out of range, issue 15's
  # cylinder) is named: neither GCC's nor clang's "undefined" group holds it.
  # CI builds this with GCC and with clang (.ci/run); tests/CMakeLists.txt
  # preloads each compiler's runtime its own way.
  add_compile_options(-fsanitize=address,undefined,float-cast-overflow
                      -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined,float-cast-overflow)
endif()

if(CURVAO_FUZZ)
  # The fuzz targets (fuzz/, .ci/fuzz.sh): everything they link is built with
  # the fuzzer's coverage and ASan+UBSan, float-cast-overflow named (not in
  # "undefined"); the targets themselves add -fsanitize=fuzzer at link.
  if(NOT CMAKE_C_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "CURVAO_FUZZ needs clang (CC=clang CXX=clang++)")
  endif()
  set(CURVAO_FUZZ_SANITIZERS address,undefined,float-cast-overflow)
  add_compile_options(-fsanitize=fuzzer-no-link,${CURVAO_FUZZ_SANITIZERS}
                      -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${CURVAO_FUZZ_SANITIZERS})
endif()

include(GNUInstallDirs)
find_package(PkgConfig REQUIRED)
include(cmake/curvao_shaders.cmake)

# The floor plan (docs/ARCHITECTURE.md): each folder is a target that
# exports only its own directory, so an #include across a rule fails to
# compile.
#   src/curvao   installed headers          (every user)
#   src/gl       GL loader + helpers        (compiled into the library)
#   src/lib      the library                (sees src/curvao, src/gl)
#   src/tools/*  tool wings, never installed (see the public header, src/gl
#                and the wings they link; never src/cli)
#   src/cli      getopt and dispatch        (the `curvao` executable)
#   src/sample   the integration sample     (the public header alone)
add_subdirectory(src/lib)

if(CURVAO_BUILD_TOOLS OR CURVAO_BUILD_TESTS)
  add_subdirectory(src/tools)
endif()

if(CURVAO_FUZZ)
  if(NOT (CURVAO_BUILD_TOOLS OR CURVAO_BUILD_TESTS))
    message(FATAL_ERROR "CURVAO_FUZZ needs the tool wings (CURVAO_BUILD_TOOLS)")
  endif()
  add_subdirectory(fuzz)
endif()

# The interactive viewer: on by default where GLFW is found (pkg-config
# glfw3), so the library and the headless tools build without X.
if(CURVAO_BUILD_TOOLS)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(GLFW QUIET IMPORTED_TARGET GLOBAL glfw3)
  option(CURVAO_VIEWER "Build `curvao view` (GLFW 3 + Dear ImGui)" ${GLFW_FOUND})
  if(CURVAO_VIEWER)
    pkg_check_modules(GLFW REQUIRED IMPORTED_TARGET GLOBAL glfw3)
    add_subdirectory(src/viewer)
  endif()
endif()

if(CURVAO_BUILD_TOOLS)
  add_subdirectory(src/cli)
  add_subdirectory(src/sample)
endif()

if(CURVAO_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
