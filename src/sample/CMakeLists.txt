# The integration sample: the public header and the library, nothing else
# of the project (it makes its own EGL context and G-buffer).
find_package(OpenGL REQUIRED COMPONENTS OpenGL EGL)
add_executable(curvao_sample postprocess_sample.c)
set_target_properties(curvao_sample PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
target_link_libraries(curvao_sample PRIVATE curvao::curvao OpenGL::OpenGL OpenGL::EGL m)
target_compile_options(curvao_sample PRIVATE ${CURVAO_C_WARNINGS})
