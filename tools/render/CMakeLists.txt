# swarm-render: off-screen rendering of recorded runs (OSMesa, no display).
# Library swarm_render: scene model, GL context interface + OSMesa backend,
# renderer, PNG writer, and the log -> frames pipeline (reads logs through
# swarm_logio). The program is a thin CLI around renderRun().
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
find_package(PNG REQUIRED)

add_library(swarm_render
  bitmap_font.cpp
  camera.cpp
  camera_rigs.cpp
  gl_api.cpp
  gl_program.cpp
  glyph_meshes.cpp
  image.cpp
  osmesa_context.cpp
  png_writer.cpp
  progress.cpp
  render_options.cpp
  render_run.cpp
  renderer.cpp
  renderer_shaders.cpp
  run_index.cpp
  scene_builder.cpp
  scene_parts.cpp
  summary_scene.cpp
  video_sink.cpp
  voxel_surface.cpp
  world_loader.cpp)
# Users include "render/<header>.hpp".
target_include_directories(swarm_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
# OctoMap ships variables, not a target.
target_include_directories(swarm_render SYSTEM PRIVATE ${OCTOMAP_INCLUDE_DIRS})
target_link_libraries(swarm_render
  PUBLIC swarm_logio Eigen3::Eigen
  PRIVATE PkgConfig::OSMESA PNG::PNG ${OCTOMAP_LIBRARIES})

add_executable(swarm-render main.cpp)
target_link_libraries(swarm-render PRIVATE swarm_render CLI11::CLI11)
install(TARGETS swarm-render RUNTIME DESTINATION bin)

# Synthetic runs and worlds for the tests and the benchmark.
add_subdirectory(synth)
