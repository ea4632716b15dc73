# The verification harness library: references, convergence studies, plateau metrics, scene
# families, goldens and their differ, comparisons, stability sweeps, benchmarks, reports and the
# provenance stamped on every output. It sits on the physics library (ep1d::lib) and is what the
# ep1d CLI (verification/cli) and the suites (verification/suites) are built on.
file(GLOB EP1D_HARNESS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(ep1d_harness STATIC ${EP1D_HARNESS_SOURCES})
add_library(ep1d::harness ALIAS ep1d_harness)
target_include_directories(ep1d_harness PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(ep1d_harness PUBLIC ep1d::lib)

# Provenance stamped on outputs and goldens (the git SHA is read at run time when available).
target_compile_definitions(ep1d_harness PRIVATE
  EP1D_COMPILER="${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}"
  EP1D_BUILD_TYPE="${CMAKE_BUILD_TYPE}"
  EP1D_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  EP1D_VERSION="${PROJECT_VERSION}")
