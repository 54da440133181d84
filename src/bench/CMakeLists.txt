# drumdem bench: the per-step cost of a drum scene in established flow, and the cache of prepared
# states it times (used by src/cli/bench_command.cpp; the Google Benchmark programs are in bench/).
add_library(drumdem_bench_harness
  bench_harness.cpp
  entry_lock.cpp
  prepared_state.cpp
  step_timing.cpp
)
target_include_directories(drumdem_bench_harness PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(drumdem_bench_harness PUBLIC drumdem_drum PRIVATE drumdem_warnings)
