# Input and output: configuration schemas, LAMMPS files, atomic writes, manifests.
find_package(ZLIB REQUIRED)
file(GLOB IO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(sfrdem_io ${IO_SOURCES})
target_include_directories(sfrdem_io PUBLIC $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}>
                                           $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/sfrdem>)
sfrdem_installed_library(sfrdem_io io)
target_link_libraries(sfrdem_io PUBLIC sfrdem_engine sfrdem_measure nlohmann_json::nlohmann_json spdlog::spdlog
                                PRIVATE ZLIB::ZLIB $<BUILD_INTERFACE:sfrdem_options>)
