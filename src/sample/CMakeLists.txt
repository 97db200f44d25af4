# The integration samples: the public header and the library, nothing else
# of the project (it makes its own EGL context and G-buffer).
find_package(OpenGL REQUIRED COMPONENTS OpenGL EGL)
add_executable(curvao_sample postprocess_sample.c)
set_target_properties(curvao_sample PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
target_link_libraries(curvao_sample PRIVATE curvao::curvao OpenGL::OpenGL OpenGL::EGL m)
target_compile_options(curvao_sample PRIVATE ${CURVAO_C_WARNINGS})
# The depth-only sample: a forward renderer with a depth buffer and no
# normals (normal_texture = 0), the same rules.
add_executable(curvao_depth_only_sample depth_only_sample.c)
set_target_properties(curvao_depth_only_sample PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
target_link_libraries(curvao_depth_only_sample PRIVATE curvao::curvao OpenGL::OpenGL OpenGL::EGL m)
target_compile_options(curvao_depth_only_sample PRIVATE ${CURVAO_C_WARNINGS})
