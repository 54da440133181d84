# Interchangeable time integrators, all fed by the one force kernel.
add_library(drumdem_integrators
  registry.cpp
  velocity_verlet.cpp
)
target_include_directories(drumdem_integrators PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(drumdem_integrators PUBLIC drumdem_core PRIVATE drumdem_warnings)
