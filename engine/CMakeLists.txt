# The DEM engine: particles, contact laws, neighbour search, walls, boundaries, the step graph.
file(GLOB ENGINE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(sfrdem_engine ${ENGINE_SOURCES})
target_include_directories(sfrdem_engine PUBLIC $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}>
                                           $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/sfrdem>)
sfrdem_installed_library(sfrdem_engine engine)
target_link_libraries(sfrdem_engine PUBLIC Eigen3::Eigen TBB::tbb OpenMP::OpenMP_CXX spdlog::spdlog
                                    PRIVATE $<BUILD_INTERFACE:sfrdem_options>)
# -fno-math-errno and -fno-trapping-math let the branch-free contact loop vectorise (nothing reads errno
# or floating-point exception flags); neither changes a result. No -ffast-math: results must match
# LAMMPS and stay reproducible. -ffp-contract=off: no fused multiply-add, so that the AVX2 and AVX-512
# paths (cpu_path.hpp) give the bits of the baseline one.
# -Wno-psabi: the motion loops' four-lane vectors (motion_kernels.hpp) are inlined into each path's
# loops, and the baseline path never runs them; GCC's note that passing a 32-byte vector by value
# without AVX changes the calling convention concerns calls that do not happen across a library.
target_compile_options(sfrdem_engine PRIVATE -O3 -fno-math-errno -fno-trapping-math -ffp-contract=off -Wno-psabi)
# One path only in a native build (the build machine's) and under the sanitizers: there the paths'
# fully inlined copies of the step would take most of CI's compile time, and they run the same source.
if(SFRDEM_NATIVE OR SFRDEM_ANY_SANITIZER)
  target_compile_definitions(sfrdem_engine PRIVATE SFRDEM_SINGLE_CPU_PATH)
endif()
