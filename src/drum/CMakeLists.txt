# The drum simulation: scenes and what runs them.
add_library(drumdem_drum
  scene_io.cpp
  toml_guard.cpp
  drum_setup.cpp
  observables.cpp
  drum_run.cpp
  bench.cpp
  checkpoint.cpp
)
target_include_directories(drumdem_drum PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(drumdem_drum
  PUBLIC drumdem_integrators drumdem_core tomlplusplus::tomlplusplus
  PRIVATE drumdem_verification drumdem_output nlohmann_json::nlohmann_json
  PRIVATE drumdem_warnings)
