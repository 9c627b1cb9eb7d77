# The command-line program: a thin layer over the scenario registry. Every app/*_command.cpp registers
# its own sub-command, so adding one touches no central list.
file(GLOB APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(sfrdem ${APP_SOURCES})
target_link_libraries(sfrdem PRIVATE sfrdem_scenarios sfrdem_sfr CLI11::CLI11 nlohmann_json::nlohmann_json
                                     spdlog::spdlog sfrdem_options)
target_compile_definitions(sfrdem PRIVATE SFRDEM_VERSION="${PROJECT_VERSION}"
                                          SFRDEM_GIT_REVISION="${SFRDEM_GIT_REVISION}")
set_target_properties(sfrdem PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
install(TARGETS sfrdem RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
