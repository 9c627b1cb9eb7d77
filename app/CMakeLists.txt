# The command-line program: a thin layer over the scenario registry. Every app/*_command.cpp registers
# its own sub-command, so adding one touches no central list.
file(GLOB APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
# The git revision goes into every manifest so that a result can be traced to its code; it is
# written at build time (cmake/write_git_revision.cmake), so a commit since configuring is seen.
set(SFRDEM_REVISION_SOURCE ${CMAKE_CURRENT_BINARY_DIR}/git_revision.cpp)
add_custom_target(sfrdem_git_revision
                  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUTPUT=${SFRDEM_REVISION_SOURCE}
                          -P ${PROJECT_SOURCE_DIR}/cmake/write_git_revision.cmake
                  BYPRODUCTS ${SFRDEM_REVISION_SOURCE} VERBATIM)
add_executable(sfrdem ${APP_SOURCES} ${SFRDEM_REVISION_SOURCE})
add_dependencies(sfrdem sfrdem_git_revision)
target_link_libraries(sfrdem PRIVATE sfrdem_workflow sfrdem_scenarios sfrdem_sfr CLI11::CLI11 nlohmann_json::nlohmann_json
                                     spdlog::spdlog sfrdem_options)
target_compile_definitions(sfrdem PRIVATE SFRDEM_VERSION="${PROJECT_VERSION}")
set_target_properties(sfrdem PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
install(TARGETS sfrdem RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
