# The ep1d library and the ep1d command line.
#
# Sources are collected per component folder (core, riemann, io, exact, scheme, harness, ...): a
# new .cpp in a component folder joins the library at the next configure (CONFIGURE_DEPENDS).
file(GLOB_RECURSE EP1D_LIBRARY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(ep1d_lib STATIC ${EP1D_LIBRARY_SOURCES})
add_library(ep1d::lib ALIAS ep1d_lib)
set_target_properties(ep1d_lib PROPERTIES OUTPUT_NAME ep1d)
target_include_directories(ep1d_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(ep1d_lib PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json Boost::headers ep1d_flags)

file(GLOB EP1D_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/app/*.cpp)
add_executable(ep1d ${EP1D_APP_SOURCES})
target_link_libraries(ep1d PRIVATE ep1d::lib)

# Provenance baked into outputs and goldens (git SHA is read at run time when available).
target_compile_definitions(ep1d_lib PRIVATE
  EP1D_COMPILER="${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}"
  EP1D_BUILD_TYPE="${CMAKE_BUILD_TYPE}"
  EP1D_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  EP1D_VERSION="${PROJECT_VERSION}")
