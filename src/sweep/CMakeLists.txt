# The sweep engine (`drumdem sweep`): plans, the pool of `drumdem run` children, MPI, SLURM, report.
add_library(drumdem_sweep
  plan.cpp
  point_record.cpp
  point_lock.cpp
  child_process.cpp
  pool.cpp
  mpi_dispatch.cpp
  report.cpp
  status.cpp
  sbatch.cpp
  sweep.cpp
)
target_include_directories(drumdem_sweep PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(drumdem_sweep
  PUBLIC nlohmann_json::nlohmann_json
  PRIVATE drumdem_drum drumdem_output drumdem_build_info tomlplusplus::tomlplusplus drumdem_warnings)
if(MPI_CXX_FOUND)
  target_link_libraries(drumdem_sweep PRIVATE MPI::MPI_CXX)
  target_compile_definitions(drumdem_sweep PRIVATE DRUMDEM_HAVE_MPI=1)
endif()
