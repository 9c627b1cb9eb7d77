# Input and output: configuration schemas, LAMMPS files, atomic writes, manifests.
find_package(ZLIB REQUIRED)
file(GLOB IO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(sfrdem_io ${IO_SOURCES})
target_include_directories(sfrdem_io PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(sfrdem_io PUBLIC sfrdem_engine sfrdem_measure nlohmann_json::nlohmann_json spdlog::spdlog
                                PRIVATE ZLIB::ZLIB sfrdem_options)
