# Interchangeable time integrators, all fed by the one force kernel.
add_library(drumdem_integrators
  registry.cpp
  velocity_verlet.cpp
  verlet_step.cpp
  gear.cpp
  gear_pairs.cpp
  arkode_erk.cpp
  arkode_vector_ops.cpp
  odeint_steppers.cpp
)
target_include_directories(drumdem_integrators PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(drumdem_integrators
  PUBLIC drumdem_core OpenMP::OpenMP_CXX
  PRIVATE SUNDIALS::arkode_shared SUNDIALS::nvecserial_shared Boost::headers drumdem_warnings)
