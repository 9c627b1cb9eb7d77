# Scenarios register themselves from their own files, so this is an OBJECT library: every object file
# is linked into every program that uses it, and no registration is dropped by the linker.
file(GLOB_RECURSE SCENARIO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(sfrdem_scenarios OBJECT ${SCENARIO_SOURCES})
target_include_directories(sfrdem_scenarios PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(sfrdem_scenarios PUBLIC sfrdem_io sfrdem_engine sfrdem_sfr sfrdem_measure PRIVATE sfrdem_options)
# The scenes' plot scripts into share/sfrdem/scripts (what they share is the Python package's
# sfrdem.plotting).
sfrdem_plot_scripts()
