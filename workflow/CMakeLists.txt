# What runs many scenes: campaigns (expansion, plans, case processes, Slurm scripts, results and
# reports) and studies (speed against accuracy, the stability map). Only the program and the tests
# link it; no library does (tests/docs/layers_test.cpp). An OBJECT library like the scenes it runs:
# it takes their usage requirements without copying their object files, which every program links
# once, directly.
file(GLOB_RECURSE WORKFLOW_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(sfrdem_workflow OBJECT ${WORKFLOW_SOURCES})
target_include_directories(sfrdem_workflow PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(sfrdem_workflow PUBLIC sfrdem_scenarios PRIVATE sfrdem_options)
# The studies' charts beside the scenes' plot scripts in share/sfrdem/scripts.
sfrdem_plot_scripts()
