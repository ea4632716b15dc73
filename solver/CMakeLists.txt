# The ep1d physics library: core (materials, EOS, strength, options), riemann (MHLLCEP, HLLCE and
# their wave-speed strategies), exact (the exact Riemann solver), scheme (the Lagrangian scheme)
# and io (the scene and model JSON they read). Nothing here spawns a process or writes a report:
# that is the harness (verification/harness), one floor up.
#
# Sources are collected per component folder: a new .cpp in src/<component>/ joins the library at
# the next configure (CONFIGURE_DEPENDS).
file(GLOB_RECURSE EP1D_LIBRARY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(ep1d_lib STATIC ${EP1D_LIBRARY_SOURCES})
add_library(ep1d::lib ALIAS ep1d_lib)
set_target_properties(ep1d_lib PROPERTIES OUTPUT_NAME ep1d)
target_include_directories(ep1d_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(ep1d_lib PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json Boost::headers ep1d_flags)

# The two sweep units (src/scheme/face_sweep.cpp, node_sweep.cpp) hold the flattened kernels
# (ep1d/core/inline.hpp) and little else. GCC charges flatten's inlining to the unit's growth budget
# (--param inline-unit-growth, 40 % of the unit's size by default), which a unit of kernels alone
# exhausts: the inliner then leaves calls out of line inside the kernels (Eigen's four-lane
# assignment loops in WENO3, the wave-speed policies in the node loops). At 100 % every call inlines
# (-fopt-info-inline-missed reports no growth-limited call). Sanitizer builds inline nothing by force.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND NOT EP1D_SANITIZE)
  set_source_files_properties(src/scheme/face_sweep.cpp src/scheme/node_sweep.cpp
                              PROPERTIES COMPILE_OPTIONS "--param=inline-unit-growth=100")
endif()
