# The library, curvao::curvao: the installed headers (src/curvao), the GL
# layer (src/gl, compiled in) and the AO shaders (shaders/ao, validated and
# embedded). It links no GL implementation and no windowing library: GL
# functions come through the caller's loader (curvao.h).
set(ao_dir ${PROJECT_SOURCE_DIR}/shaders/ao)
set(api_dir ${PROJECT_SOURCE_DIR}/src/curvao)
# cao_constants.h is read by the C oracle and the GLSL alike (#defines only).
file(GLOB ao_shaders CONFIGURE_DEPENDS ${ao_dir}/*.glsl ${ao_dir}/*.vert
     ${ao_dir}/*.frag)
list(APPEND ao_shaders ${api_dir}/cao_constants.h)
file(GLOB ao_passes CONFIGURE_DEPENDS ${ao_dir}/*.vert ${ao_dir}/*.frag)
# Each pass is checked as the library assembles it; variants whose #defines
# change the code are listed as FILE|DEFINE=V,DEFINE=V.
curvao_check_shaders(TARGET curvao_ao_shader_check DIRS ${ao_dir} ${api_dir}
  FILES ${ao_passes} DEPENDS ${ao_shaders}
  VARIANTS "${ao_dir}/curv_ball.frag|CAO_ESTIMATOR=2"
           "${ao_dir}/curv_cap.frag|CAO_ESTIMATOR=2"
           "${ao_dir}/curv_ball.frag|CAO_SOURCE_TEXTURE=1"
           "${ao_dir}/curv.frag|CAO_CREASE=2"
           "${ao_dir}/curv.frag|CAO_CONTACT=2"
           "${ao_dir}/curv.frag|CAO_CREASE=2,CAO_CONTACT=2"
           "${ao_dir}/curv.frag|CAO_SHAPE=1"
           "${ao_dir}/curv.frag|CAO_CREASE_TERM=1"
           "${ao_dir}/curv.frag|CAO_CREASE_TERM=1,CAO_CREASE=2"
           "${ao_dir}/curv.frag|CAO_CREASE_TERM=1,CAO_CONTACT=2"
           "${ao_dir}/curv.frag|CAO_CREASE_TERM=1,CAO_SHAPE=2"
           "${ao_dir}/curv.frag|CAO_CREASE_TERM=1,CAO_SOURCE_TEXTURE=1"
           "${ao_dir}/curv.frag|CAO_CREASE_TERM=1,CAO_FOOTPRINT=1"
           "${ao_dir}/hbao.frag|CAO_DIRECTIONS=4,CAO_STEPS=3"
           "${ao_dir}/crytek.frag|CAO_SAMPLES=64"
           "${ao_dir}/gtao.frag|CAO_SLICES=8,CAO_STEPS=16"
           "${ao_dir}/blur.frag|CAO_BLUR_RADIUS=1"
           "${ao_dir}/hbao.frag|CAO_FRAME_NOISE=1"
           "${ao_dir}/crytek.frag|CAO_FRAME_NOISE=1"
           "${ao_dir}/gtao.frag|CAO_FRAME_NOISE=1"
           "${ao_dir}/denoise.frag|CAO_DENOISE_FINAL=1"
           "${ao_dir}/upsample_ao.frag|CAO_UPSAMPLE_BILINEAR=1"
           "${ao_dir}/upsample_ao.frag|CAO_UPSAMPLE_BILINEAR=1,CAO_UPSAMPLE_DEPTH_TESTED=1"
           "${ao_dir}/crease_runs.frag|CAO_RUNS_HALVES=1")
set(embedded ${CMAKE_BINARY_DIR}/generated/cao_shaders.c)
curvao_embed_shaders(OUT ${embedded} FUNC cao__shader_find FILES ${ao_shaders})

# The GL layer: the library compiles it in; the tools include its headers
# (curvao_gl_api) and take its symbols from the library they link.
add_library(curvao_gl OBJECT ${PROJECT_SOURCE_DIR}/src/gl/cao_gl.c
                             ${PROJECT_SOURCE_DIR}/src/gl/glh.c)
target_include_directories(curvao_gl PRIVATE ${PROJECT_SOURCE_DIR}/src/gl)
target_compile_options(curvao_gl PRIVATE ${CURVAO_C_WARNINGS})
set_target_properties(curvao_gl PROPERTIES POSITION_INDEPENDENT_CODE ON)
add_library(curvao_gl_api INTERFACE)
target_include_directories(curvao_gl_api INTERFACE ${PROJECT_SOURCE_DIR}/src/gl)

add_library(curvao_lib
  cao_context.c cao_methods.c cao_render.c cao_gl_state.c cao_curv.c cao_ssao.c
  cao_frame_noise.c cao_prefilter.c cao_normals.c cao_halfres.c
  cao_crease_mask.c cao_depth_mip.c cao_footprint.c
  curvao_math.c cao_closed_forms.c $<TARGET_OBJECTS:curvao_gl> ${embedded})
add_library(curvao::curvao ALIAS curvao_lib)
# Nothing is embedded before every pass has been validated.
add_dependencies(curvao_lib curvao_ao_shader_check)
set(public_headers ${PROJECT_SOURCE_DIR}/src/curvao/curvao.h
                   ${PROJECT_SOURCE_DIR}/src/curvao/curvao_math.h
                   ${PROJECT_SOURCE_DIR}/src/curvao/curvao_methods.h
                   ${api_dir}/cao_constants.h)
set_target_properties(curvao_lib PROPERTIES OUTPUT_NAME curvao EXPORT_NAME curvao
                      PUBLIC_HEADER "${public_headers}"
                      POSITION_INDEPENDENT_CODE ON)
target_include_directories(curvao_lib
  PUBLIC $<BUILD_INTERFACE:${api_dir}>
         $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/curvao>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/src/gl)
# dlsym for the default loader (glibc >= 2.34 has it in libc; CMAKE_DL_LIBS
# covers older ones).
target_link_libraries(curvao_lib PRIVATE m ${CMAKE_DL_LIBS})
target_compile_options(curvao_lib PRIVATE ${CURVAO_C_WARNINGS})

install(TARGETS curvao_lib EXPORT curvaoTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        PUBLIC_HEADER DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/curvao)
include(CMakePackageConfigHelpers)
set(CURVAO_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/curvao)
install(EXPORT curvaoTargets NAMESPACE curvao:: FILE curvaoTargets.cmake
        DESTINATION ${CURVAO_CMAKE_DIR})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/curvaoConfig.cmake.in
  ${CMAKE_BINARY_DIR}/curvaoConfig.cmake INSTALL_DESTINATION ${CURVAO_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_BINARY_DIR}/curvaoConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/curvaoConfig.cmake
              ${CMAKE_BINARY_DIR}/curvaoConfigVersion.cmake
        DESTINATION ${CURVAO_CMAKE_DIR})
