# The ep1d command line: the harness's front door. Built at the top of the build tree
# (build/<preset>/ep1d), where the README, the CTest registrations and the scripts find it.
file(GLOB EP1D_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(ep1d ${EP1D_CLI_SOURCES})
target_link_libraries(ep1d PRIVATE ep1d::harness)
set_target_properties(ep1d PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
