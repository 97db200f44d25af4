# The interactive viewer (`curvao view`): GLFW 3 window, Dear ImGui panel
# (Debian's libimgui-dev: a static libimgui with the GLFW and OpenGL 3
# backends, pkg-config imgui). Uses the tool wings (the bench's metrics and
# the reference for the live error) and the public header;
# all C++ is in ui.cpp behind ui.h. viewer_internal.h is private to the room.
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
add_library(curvao_viewer STATIC viewer.c viewer_args.c viewer_camera.c
            viewer_render.c viewer_display.c viewer_ref.c viewer_path.c viewer_state.c
            ui.cpp)
target_include_directories(curvao_viewer PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(curvao_viewer PUBLIC curvao_pipeline curvao_bench
                      curvao_reference curvao::curvao
                      PkgConfig::GLFW PkgConfig::IMGUI)
target_compile_options(curvao_viewer PRIVATE
  $<$<COMPILE_LANGUAGE:C>:${CURVAO_C_WARNINGS}>
  $<$<COMPILE_LANGUAGE:CXX>:${CURVAO_WARNINGS}>)
