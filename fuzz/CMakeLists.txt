# libFuzzer targets (DRUMDEM_FUZZ=ON, clang; docs/reliability.md, scripts/fuzz.sh): the scene
# reader with --set overrides, the collision-case reader and the checkpoint reader.
foreach(target fuzz_scene fuzz_cases fuzz_checkpoint)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE drumdem_drum drumdem_verification drumdem_integrators drumdem_core)
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
