# Google Benchmark programs: per-step cost of the kernel's parts and of each integrator.
add_executable(bench_kernel bench_kernel.cpp)
target_link_libraries(bench_kernel PRIVATE drumdem_verification drumdem_integrators drumdem_core
                      benchmark::benchmark drumdem_warnings)

# Cost per particle-step against disc count (10^3 ... 10^6).
add_executable(bench_scaling bench_scaling.cpp)
target_link_libraries(bench_scaling PRIVATE drumdem_drum drumdem_verification drumdem_integrators drumdem_core benchmark::benchmark
                      drumdem_warnings)

# The cache-line round trip between two threads (what the shared step's barriers cost).
find_package(Threads REQUIRED)
add_executable(core_latency core_latency.cpp)
target_link_libraries(core_latency PRIVATE Threads::Threads drumdem_warnings)
