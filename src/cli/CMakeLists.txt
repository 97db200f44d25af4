# The `curvao` executable: getopt and dispatch over the tool wings.
add_executable(curvao_cli main.c cmd_render.c cmd_reference.c cmd_bench.c)
set_target_properties(curvao_cli PROPERTIES OUTPUT_NAME curvao
                      RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
target_link_libraries(curvao_cli PRIVATE curvao_bench)
if(TARGET curvao_viewer)
  target_link_libraries(curvao_cli PRIVATE curvao_viewer)
  target_compile_definitions(curvao_cli PRIVATE CURVAO_HAVE_VIEWER=1)
endif()
target_compile_options(curvao_cli PRIVATE ${CURVAO_C_WARNINGS})
install(TARGETS curvao_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
