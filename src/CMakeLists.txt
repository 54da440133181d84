# The model: contact law, state, force kernel, system, neighbour search, initial packings,
# the restitution-to-damping calibration.
add_library(drumdem_core
  model.cpp
  pair_table.cpp
  force_kernel.cpp
  kernel_commit.cpp
  system.cpp
  thread_partition.cpp
  disc_order.cpp
  neighbours.cpp
  packing.cpp
  calibration.cpp
)
target_include_directories(drumdem_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(drumdem_core PUBLIC OpenMP::OpenMP_CXX PRIVATE drumdem_warnings)
