cmake_minimum_required(VERSION 3.25)
project(drumdem VERSION 0.1.0 LANGUAGES C CXX)

# Release by default: the physics runs are long and the benchmarks must mean something.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(DRUMDEM_NATIVE "Tune for the build machine's CPU (-march=native): +10 % in the drum step, see docs/performance.md" ON)
option(DRUMDEM_BUILD_TESTS "Build the GoogleTest suite" ON)
option(DRUMDEM_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(DRUMDEM_WERROR "Treat warnings as errors (the test command, scripts/run_tests.sh, turns it on)" OFF)

# Every target of the project, and only those, get the strict warning set and the CPU tuning.
add_library(drumdem_warnings INTERFACE)
target_compile_options(drumdem_warnings INTERFACE -Wall -Wextra -Wpedantic)
if(DRUMDEM_WERROR)
  target_compile_options(drumdem_warnings INTERFACE -Werror)
endif()
if(DRUMDEM_NATIVE)
  target_compile_options(drumdem_warnings INTERFACE -march=native)
endif()

find_package(SUNDIALS 6 REQUIRED)
find_package(Boost 1.74 REQUIRED)
find_package(GSL 2.7 REQUIRED)
find_package(tomlplusplus 3 REQUIRED)
find_package(CLI11 2 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(OpenMP REQUIRED COMPONENTS CXX)
# MPI (Debian: libopenmpi-dev, openmpi-bin) only for `drumdem sweep --mpi`; without it the sweep's
# local pool and SLURM arrays still work, and --mpi says the build has none.
find_package(MPI COMPONENTS CXX)

# --- Reliability builds (docs/reliability.md) ---------------------------------------------------
# DRUMDEM_SANITIZE: sanitizers for every target of a build (scripts/run_tests.sh configures
# ./build-asan with address,undefined); any report aborts the program (no recovery), so a test fails.
# DRUMDEM_FUZZ: the libFuzzer targets of fuzz/ (clang only; scripts/fuzz.sh): every target built
# with libFuzzer's coverage and ASan + UBSan, and toml++ compiled from its headers so that its
# parser is instrumented too (with its assertions as in the shipped library: fuzz/toml_as_shipped.hpp).
set(DRUMDEM_SANITIZE "" CACHE STRING "Sanitizers for every target, e.g. address,undefined (empty: none)")
option(DRUMDEM_FUZZ "Build the libFuzzer targets in fuzz/ (clang only)" OFF)
if(DRUMDEM_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "DRUMDEM_FUZZ=ON needs clang: configure with -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++")
  endif()
  set(DRUMDEM_SANITIZE "address,undefined")
  add_compile_options(-fsanitize=fuzzer-no-link)
  set_target_properties(tomlplusplus::tomlplusplus PROPERTIES INTERFACE_COMPILE_OPTIONS
                        "-DTOML_HEADER_ONLY=1;-include;${PROJECT_SOURCE_DIR}/fuzz/toml_as_shipped.hpp")
endif()
if(DRUMDEM_SANITIZE)
  add_compile_options(-fsanitize=${DRUMDEM_SANITIZE} -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${DRUMDEM_SANITIZE})
endif()
if(DRUMDEM_FUZZ)
  add_subdirectory(fuzz)
endif()
# ------------------------------------------------------------------------------------------------

add_subdirectory(src)
add_subdirectory(src/output)
add_subdirectory(src/bench)
add_subdirectory(integrators)
add_subdirectory(verification)
add_subdirectory(src/drum)
add_subdirectory(src/sweep)
add_subdirectory(src/cli)

if(DRUMDEM_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
  # The tree stays in its .clang-format style (clang-format 14, Debian package clang-format).
  find_program(DRUMDEM_CLANG_FORMAT NAMES clang-format-14 clang-format)
  if(DRUMDEM_CLANG_FORMAT)
    add_test(NAME Format.SourcesFollowClangFormat
             COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/check_format.sh ${DRUMDEM_CLANG_FORMAT})
  endif()
endif()
if(DRUMDEM_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
