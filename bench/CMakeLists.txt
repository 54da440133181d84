# Google Benchmark programs: per-step cost of the kernel's parts and of each integrator.
add_executable(bench_kernel bench_kernel.cpp)
target_link_libraries(bench_kernel PRIVATE drumdem_verification drumdem_integrators drumdem_core
                      benchmark::benchmark drumdem_warnings)
