# Analytic and reference checks: independent of the integrators they judge.
add_library(drumdem_verification
  gsl_support.cpp
  phased_contact.cpp
  reference_solver.cpp
  collision_case.cpp
  collision_run.cpp
  collision_reference.cpp
  reference_2d.cpp
  collision_report.cpp
  convergence.cpp
  convergence_study.cpp
  many_disc.cpp
  reference_case_file.cpp
  momentum_cloud.cpp
  collision_tolerances.cpp
)
target_include_directories(drumdem_verification PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(drumdem_verification
  PUBLIC drumdem_integrators drumdem_core nlohmann_json::nlohmann_json
  PRIVATE GSL::gsl drumdem_warnings)

# The gate in front of a drum run: the scene's collisions, step and budgets (drumdem verify/advise).
add_library(drumdem_gate gate.cpp chi_convergence.cpp)
target_include_directories(drumdem_gate PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(drumdem_gate PUBLIC drumdem_verification drumdem_drum nlohmann_json::nlohmann_json
                      PRIVATE drumdem_warnings)
