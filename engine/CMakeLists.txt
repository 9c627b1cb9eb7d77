# The DEM engine: particles, contact laws, neighbour search, walls, boundaries, the step graph.
file(GLOB ENGINE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(sfrdem_engine ${ENGINE_SOURCES})
target_include_directories(sfrdem_engine PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(sfrdem_engine PUBLIC Eigen3::Eigen TBB::tbb OpenMP::OpenMP_CXX spdlog::spdlog
                                    PRIVATE sfrdem_options)
# The hot loops are written for the compiler to keep in registers; keep floating point strict (no
# -ffast-math) so results match LAMMPS and stay reproducible.
target_compile_options(sfrdem_engine PRIVATE -O3)
