# Stochastic Flow Rule predictions: pure numerics, Eigen only (no engine types).
file(GLOB SFR_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(sfrdem_sfr ${SFR_SOURCES})
target_include_directories(sfrdem_sfr PUBLIC $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}>
                                           $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/sfrdem>)
sfrdem_installed_library(sfrdem_sfr sfr)
target_link_libraries(sfrdem_sfr PUBLIC Eigen3::Eigen PRIVATE $<BUILD_INTERFACE:sfrdem_options>)
