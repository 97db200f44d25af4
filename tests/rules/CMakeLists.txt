# Rule tests: the build enforces the floor plan (top CMakeLists.txt).
#
# Each file here includes one header. It is compiled as an EXCLUDE_FROM_ALL
# object library in a "room": exactly the include directories a source file
# of that folder gets (the library's private view, a wing and what it links,
# the public header alone, the command line). A ctest per target runs
# `cmake --build <build> --target <target>`:
#   rule_*     breaks one rule (the room may not see the header): the build
#              must fail (WILL_FAIL).
#   rule_ok_*  positive controls, which must build: every header the rules
#              name compiles in a room that may see it (so a rule cannot pass
#              on a misspelt or broken header), and every room a rule uses
#              builds a legal include (so it cannot pass on a broken room).
#
#   rule_lib_includes_tools       src/lib includes "scene.h"         (fails)
#   rule_wing_includes_cli        a wing (bench, which links every other
#                                 wing) includes "cli_cmds.h"        (fails)
#   rule_wing_includes_unlinked   the scene wing includes "reference.h"
#                                 (the reference wing links scene, not the
#                                 other way round)                   (fails)
#   rule_wing_includes_internal   the gpu wing includes "cao_internal.h"
#                                 (wings see src/gl, not src/lib)    (fails)
#   rule_public_includes_gl       the sample / test_api includes "glh.h"
#   rule_public_includes_internal ... includes "cao_internal.h"
#   rule_public_includes_tools    ... includes "scene.h"             (fail)
#   rule_viewer_includes_internal src/viewer includes "cao_internal.h"
#   rule_viewer_includes_cli      ... includes "cli_cmds.h"         (fail)
#   rule_ok_viewer(_public)       src/viewer: "scene.h", "curvao.h"
#   rule_ok_lib, rule_ok_lib_gl   src/lib: "cao_internal.h", "glh.h"
#   rule_ok_public                the public room: "curvao.h"
#   rule_ok_scene                 the scene wing: "scene.h"
#   rule_ok_reference             the reference wing: "reference.h"
#   rule_ok_gpu                   the gpu wing: "glh.h"
#   rule_ok_bench                 the bench wing: "reference.h" (it links it)
#   rule_ok_cli                   src/cli: "cli_cmds.h"
#
# The tests build in the shared build tree, so they hold one resource lock.

# curvao_rule(NAME SOURCE ROOM [BREAKS]): NAME compiles SOURCE in ROOM:
#   lib     the library's own view (curvao_lib's INCLUDE_DIRECTORIES)
#   public  the installed headers alone (curvao::curvao), as src/sample
#   cli     src/cli: its folder and what curvao_cli links
#   <wing>  a wing of src/tools: what linking curvao_<wing> gives, which is
#           what the wing's sources see (its folder and its PUBLIC links)
function(curvao_rule name source room)
  cmake_parse_arguments(A "BREAKS" "" "" ${ARGN})
  add_library(${name} OBJECT EXCLUDE_FROM_ALL ${source})
  if(room STREQUAL "lib")
    target_include_directories(${name} PRIVATE
      $<TARGET_PROPERTY:curvao_lib,INCLUDE_DIRECTORIES>)
  elseif(room STREQUAL "public")
    target_link_libraries(${name} PRIVATE curvao::curvao)
  elseif(room STREQUAL "cli")
    get_target_property(cli_links curvao_cli LINK_LIBRARIES)
    target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/src/cli)
    target_link_libraries(${name} PRIVATE ${cli_links})
  elseif(TARGET curvao_${room})
    target_link_libraries(${name} PRIVATE curvao_${room})
  else()
    message(FATAL_ERROR "curvao_rule(${name}): no room ${room}")
  endif()
  add_test(NAME ${name}
           COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --config $<CONFIG>
                   --target ${name})
  set_tests_properties(${name} PROPERTIES TIMEOUT 300
                       RESOURCE_LOCK curvao_build_tree WILL_FAIL ${A_BREAKS})
endfunction()

# Rules: each build must fail.
curvao_rule(rule_lib_includes_tools include_scene.c lib BREAKS)
curvao_rule(rule_wing_includes_cli include_cli_cmds.c bench BREAKS)
curvao_rule(rule_wing_includes_unlinked include_reference.c scene BREAKS)
curvao_rule(rule_wing_includes_internal include_cao_internal.c gpu BREAKS)
curvao_rule(rule_public_includes_gl include_glh.c public BREAKS)
curvao_rule(rule_public_includes_internal include_cao_internal.c public BREAKS)
curvao_rule(rule_public_includes_tools include_scene.c public BREAKS)

# Positive controls: each build must succeed.
curvao_rule(rule_ok_lib include_cao_internal.c lib)
curvao_rule(rule_ok_lib_gl include_glh.c lib)
curvao_rule(rule_ok_public include_curvao.c public)
curvao_rule(rule_ok_scene include_scene.c scene)
curvao_rule(rule_ok_reference include_reference.c reference)
curvao_rule(rule_ok_gpu include_glh.c gpu)
curvao_rule(rule_ok_bench include_reference.c bench)
curvao_rule(rule_ok_cli include_cli_cmds.c cli)

# The viewer (src/viewer): the public header and the wings it links, never
# the library's internals nor the command line.
if(TARGET curvao_viewer)
  curvao_rule(rule_viewer_includes_internal include_cao_internal.c viewer BREAKS)
  curvao_rule(rule_viewer_includes_cli include_cli_cmds.c viewer BREAKS)
  curvao_rule(rule_ok_viewer include_scene.c viewer)
  curvao_rule(rule_ok_viewer_public include_curvao.c viewer)
endif()
