# The tools' wings: static libraries, never installed. Each exports only its
# own directory; a wing sees another's headers only by linking it, and none
# links the command line (src/cli). Order is the dependency order.
find_package(PkgConfig REQUIRED)
find_package(OpenGL REQUIRED COMPONENTS EGL)
pkg_check_modules(CGLM REQUIRED IMPORTED_TARGET cglm)
pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO)
find_package(assimp REQUIRED)
find_package(embree 3 REQUIRED)
find_package(cJSON REQUIRED)
find_package(ZLIB REQUIRED)
find_package(Threads REQUIRED)
find_library(OSMESA_LIBRARY OSMesa REQUIRED)

set(CURVAO_ASSET_DIR ${PROJECT_SOURCE_DIR}/.cache/meshes CACHE PATH
    "Where the quick-start set-up unpacks downloaded meshes (the dragon)")
set(CURVAO_CACHE_DIR ${PROJECT_SOURCE_DIR}/.cache/reference CACHE PATH
    "Default cache of ray-traced reference renders ($CURVAO_CACHE_DIR overrides)")

# curvao_wing(NAME dir SOURCES ... LINKS ...): one wing.
function(curvao_wing name)
  cmake_parse_arguments(A "" "" "SOURCES;LINKS" ${ARGN})
  add_library(curvao_${name} STATIC ${A_SOURCES})
  target_include_directories(curvao_${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/${name})
  target_link_libraries(curvao_${name} PUBLIC ${A_LINKS})
  target_compile_options(curvao_${name} PRIVATE
    $<$<COMPILE_LANGUAGE:C>:${CURVAO_C_WARNINGS}>
    $<$<COMPILE_LANGUAGE:CXX>:${CURVAO_WARNINGS}>)
endfunction()

# common: errors, clock, paths, hashing, images, the thread pool.
curvao_wing(common SOURCES common/util.c common/img.cpp common/pool.c
            common/outdir.c
            LINKS PkgConfig::OIIO m Threads::Threads)

# scene: scene files, analytic shapes, meshes through assimp, camera.
curvao_wing(scene SOURCES scene/scene.c scene/scene_assets.c
            scene/scene_camera.c scene/scene_json.c scene/scene_path.c scene/shapes.c scene/mesh_load.c
            LINKS curvao_common PkgConfig::CGLM assimp::assimp cjson ZLIB::ZLIB)
target_compile_definitions(curvao_scene PRIVATE CURVAO_ASSET_DIR="${CURVAO_ASSET_DIR}")

# gpu: GL contexts (EGL, OSMesa), the G-buffer, composites; its own shaders
# (shaders/tools) plus the library's GLSL includes they build on.
set(tools_dir ${PROJECT_SOURCE_DIR}/shaders/tools)
set(ao_dir ${PROJECT_SOURCE_DIR}/shaders/ao)
set(api_dir ${PROJECT_SOURCE_DIR}/src/curvao)
file(GLOB tools_passes CONFIGURE_DEPENDS ${tools_dir}/*.vert ${tools_dir}/*.frag)
set(tools_shaders ${tools_passes} ${ao_dir}/fullscreen.vert ${ao_dir}/common.glsl
    ${ao_dir}/curvature.glsl ${api_dir}/cao_constants.h)
curvao_check_shaders(TARGET curvao_tools_shader_check
  DIRS ${tools_dir} ${ao_dir} ${api_dir} FILES ${tools_passes}
  DEPENDS ${tools_shaders}
  VARIANTS "${tools_dir}/gbuffer.frag|CAO_GBUF_ALBEDO=2,CAO_GBUF_CURVATURE=3"
           "${tools_dir}/gbuffer.vert|CAO_GBUF_CURVATURE=3"
           "${tools_dir}/shade.frag|CAO_SHADE_AO=1")
set(tools_embedded ${CMAKE_BINARY_DIR}/generated/gpu_shaders.c)
curvao_embed_shaders(OUT ${tools_embedded} FUNC gpu_shader_find FILES ${tools_shaders})
curvao_wing(gpu SOURCES gpu/ctx.c gpu/ctx_egl.c gpu/ctx_osmesa.c gpu/gbuffer.c
            gpu/composite.c ${tools_embedded}
            LINKS curvao_scene curvao::curvao curvao_gl_api OpenGL::EGL
                  ${OSMESA_LIBRARY})
add_dependencies(curvao_gpu curvao_tools_shader_check)

# vcurv: per-vertex principal curvatures (the paper's own path).
curvao_wing(vcurv SOURCES vcurv/vcurv.c vcurv/vcurv_face.c vcurv/vcurv_gather.c
            vcurv/vcurv_smooth.c vcurv/vcurv_weld.c LINKS curvao_common)

# reference: Embree ray-traced AO, its sampler and its cache.
curvao_wing(reference SOURCES reference/reference.c reference/ref_embree.c
            reference/ref_sampler.c reference/ref_camera.c
            reference/ref_cache.c
            LINKS curvao_scene embree Threads::Threads)
target_compile_definitions(curvao_reference PRIVATE CURVAO_CACHE_DIR="${CURVAO_CACHE_DIR}")

# pipeline: method spec <-> cao_desc, scene -> G-buffer -> AO.
curvao_wing(pipeline SOURCES pipeline/pipeline.c pipeline/pipeline_spec.c
            LINKS curvao_gpu curvao_vcurv curvao::curvao)

# bench: the benchmark's run (presets, timing, scenes, sweeps, suites) and
# its outputs (metrics, reports, plots, sheets).
curvao_wing(bench SOURCES bench/bench_exec.c bench/bench_presets.c
            bench/bench_timing.c bench/bench_scene.c bench/bench_run.c
            bench/bench_images.c bench/bench_sweep.c bench/bench_suite.c
            bench/bench_metrics.c bench/bench_report.c bench/bench_report_md.c
            bench/bench_summary.c bench/bench_plot.c bench/bench_gnuplot.c
            bench/bench_sheet.c bench/bench_failures.c
            bench/bench_temporal.c bench/bench_path.c bench/bench_motion.c
            bench/bench_path_report.c
            LINKS curvao_pipeline curvao_reference)
# The default scenes and stiff set are found in the source tree, not the
# working directory.
target_compile_definitions(curvao_bench PRIVATE CURVAO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
