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

# The build's identity (src/build_info.hpp). The commit is written at every build by
# cmake/build_info.cmake (a target that always runs and rewrites the header only when it changes),
# so a binary names the commit it was built from, not the one cmake was configured at.
set(DRUMDEM_COMMIT_HEADER ${CMAKE_CURRENT_BINARY_DIR}/generated/drumdem_build_commit.hpp)
add_custom_target(drumdem_build_commit
  COMMAND ${CMAKE_COMMAND} -DSRC=${PROJECT_SOURCE_DIR} -DOUT=${DRUMDEM_COMMIT_HEADER}
          -P ${PROJECT_SOURCE_DIR}/cmake/build_info.cmake
  BYPRODUCTS ${DRUMDEM_COMMIT_HEADER}
  VERBATIM)
add_library(drumdem_build_info build_info.cpp)
add_dependencies(drumdem_build_info drumdem_build_commit)
target_include_directories(drumdem_build_info PUBLIC ${PROJECT_SOURCE_DIR} PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
string(TOUPPER "${CMAKE_BUILD_TYPE}" DRUMDEM_TYPE_UPPER)
set(DRUMDEM_FLAGS_TEXT "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${DRUMDEM_TYPE_UPPER}}")
if(DRUMDEM_NATIVE)
  string(APPEND DRUMDEM_FLAGS_TEXT " -march=native")
endif()
if(DRUMDEM_SANITIZE)
  string(APPEND DRUMDEM_FLAGS_TEXT " -fsanitize=${DRUMDEM_SANITIZE}")
endif()
string(STRIP "${DRUMDEM_FLAGS_TEXT}" DRUMDEM_FLAGS_TEXT)
target_compile_definitions(drumdem_build_info PRIVATE
  DRUMDEM_VERSION="${PROJECT_VERSION}"
  DRUMDEM_COMPILER="${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}"
  DRUMDEM_BUILD_TYPE="${CMAKE_BUILD_TYPE}"
  DRUMDEM_BUILD_FLAGS="${DRUMDEM_FLAGS_TEXT}")
target_link_libraries(drumdem_build_info PUBLIC nlohmann_json::nlohmann_json PRIVATE drumdem_warnings)
