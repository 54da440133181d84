# The drum simulation: scenes and what runs them.
add_library(drumdem_drum
  scene_io.cpp
  scene_text.cpp
  scene_reader.cpp
  scene_overrides.cpp
  scene_writer.cpp
  scene_validate.cpp
  toml_guard.cpp
  drum_setup.cpp
  observables.cpp
  drum_context.cpp
  drum_settle.cpp
  drum_rotate.cpp
  drum_samples.cpp
  timeseries_columns.cpp
  drum_summary.cpp
  block_average.cpp
  summary_json.cpp
  restate_errors.cpp
  drum_run.cpp
  stop_signals.cpp
  checkpoint.cpp
  output_folder.cpp
  derived_checks.cpp
  fill_memory.cpp
)
target_include_directories(drumdem_drum PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(drumdem_drum
  PUBLIC drumdem_integrators drumdem_core tomlplusplus::tomlplusplus
  PRIVATE drumdem_output drumdem_build_info nlohmann_json::nlohmann_json
  PRIVATE drumdem_warnings)
