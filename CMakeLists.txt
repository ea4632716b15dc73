cmake_minimum_required(VERSION 3.25)
project(ep1d VERSION 0.1.0 DESCRIPTION "1D elastic-plastic Riemann solver verification harness" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(EP1D_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer (the 'checked' preset)" OFF)
option(EP1D_BUILD_TESTS "Build the verification suite" ON)
option(EP1D_BUILD_BENCHMARKS "Build the Google Benchmark suite" ON)

# All dependencies come from Debian packages (ctest/install-deps.sh); nothing is downloaded.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(Boost 1.74 REQUIRED)             # header-only: Boost.Math roots and quadrature
if(EP1D_BUILD_TESTS)
  find_package(GTest REQUIRED)
endif()
if(EP1D_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
endif()

# Warnings and the checked build, applied to every ep1d target through this interface library.
add_library(ep1d_flags INTERFACE)
target_compile_options(ep1d_flags INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)
if(EP1D_SANITIZE)
  target_compile_options(ep1d_flags INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  target_link_options(ep1d_flags INTERFACE -fsanitize=address,undefined)
  target_compile_definitions(ep1d_flags INTERFACE EP1D_CHECKED=1)
endif()

# Three floors: the physics library (solver/), the harness library and the CLI on it
# (verification/harness, verification/cli), and the suites that test both (verification/suites).
add_subdirectory(solver)
if(EP1D_BUILD_TESTS)
  enable_testing()
  include(${PROJECT_SOURCE_DIR}/ctest/Ep1dTesting.cmake)
endif()
add_subdirectory(verification)
