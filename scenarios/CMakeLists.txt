# Scenarios register themselves from their own files, so this is an OBJECT library: every object file
# is linked into every program that uses it, and no registration is dropped by the linker.
file(GLOB_RECURSE SCENARIO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(sfrdem_scenarios OBJECT ${SCENARIO_SOURCES})
target_include_directories(sfrdem_scenarios PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(sfrdem_scenarios PUBLIC sfrdem_io sfrdem_engine sfrdem_sfr sfrdem_measure PRIVATE sfrdem_options)
# The plots are drawn by matplotlib scripts kept beside the code that calls them. The program finds
# them in share/sfrdem/scripts beside itself (run_report.cpp): copied there in the build folder,
# installed there under the prefix.
file(GLOB_RECURSE PLOT_SCRIPTS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.py)
foreach(script ${PLOT_SCRIPTS})
  configure_file(${script} ${CMAKE_BINARY_DIR}/share/sfrdem/scripts/${script} COPYONLY)
  get_filename_component(folder ${script} DIRECTORY)
  install(FILES ${script} DESTINATION ${CMAKE_INSTALL_DATADIR}/sfrdem/scripts/${folder})
endforeach()
