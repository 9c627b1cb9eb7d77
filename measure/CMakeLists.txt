# What is measured from particles, and how well: frames and the displacement method, blocked bins,
# flow-rate records, and the statistics of time series and of repeated runs (blocked jackknife
# errors, replica combination, transient detection, trends).
file(GLOB MEASURE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(sfrdem_measure ${MEASURE_SOURCES})
target_include_directories(sfrdem_measure PUBLIC $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}>
                                           $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/sfrdem>)
sfrdem_installed_library(sfrdem_measure measure)
target_link_libraries(sfrdem_measure PUBLIC sfrdem_engine sfrdem_sfr PRIVATE $<BUILD_INTERFACE:sfrdem_options>)
