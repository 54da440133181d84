# The drumdem executable.
add_executable(drumdem main.cpp collide_command.cpp run_command.cpp workprecision_command.cpp stress_command.cpp
               bench_command.cpp sweep_command.cpp verify_command.cpp advise_command.cpp restate_command.cpp gate_call.cpp chi_ladder.cpp)
target_link_libraries(drumdem PRIVATE drumdem_sweep drumdem_gate drumdem_bench_harness drumdem_drum drumdem_output drumdem_verification drumdem_integrators drumdem_core drumdem_build_info
                      CLI11::CLI11 OpenMP::OpenMP_CXX drumdem_warnings)
