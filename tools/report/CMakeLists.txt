# swarm-report: a run's metrics, CSV time series and gnuplot plots, from an
# LCM log or live LCM. The library (swarm_report) is the metric code fed by
# RunDecoder callbacks, independent of where the events come from; the
# program adds the file and live sources and the command line.
add_library(swarm_report
  run_description.cpp
  series_analysis.cpp
  collision_episodes.cpp
  tick_frame.cpp
  message_conversion.cpp
  run_accumulator.cpp
  event_sources.cpp
  metrics_json.cpp
  summary_table.cpp
  csv_file.cpp
  time_series_csv.cpp
  formation_snapshots.cpp
  events_csv.cpp
  obstacle_footprint.cpp
  plot_tracks.cpp
  plot_scripts.cpp
  gnuplot_runner.cpp
  report_outputs.cpp)
target_include_directories(swarm_report PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(swarm_report PUBLIC swarm_process swarm_common swarm_logio swarm_world swarm_formation Eigen3::Eigen nlohmann_json::nlohmann_json)

add_executable(swarm-report report_main.cpp)
target_link_libraries(swarm-report PRIVATE swarm_report CLI11::CLI11)
install(TARGETS swarm-report)
