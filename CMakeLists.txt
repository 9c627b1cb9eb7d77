cmake_minimum_required(VERSION 3.20)
project(sfrdem VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(SFRDEM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SFRDEM_TSAN "Build with ThreadSanitizer" OFF)
if(SFRDEM_SANITIZE AND SFRDEM_TSAN)
  message(FATAL_ERROR "SFRDEM_SANITIZE and SFRDEM_TSAN cannot be combined (the sanitizers exclude each other)")
endif()
# Either sanitizer: one CPU path, no Python or install tests (they need an uninstrumented program).
set(SFRDEM_ANY_SANITIZER ${SFRDEM_SANITIZE})
if(SFRDEM_TSAN)
  set(SFRDEM_ANY_SANITIZER ON)
endif()
option(SFRDEM_BUILD_BENCH "Build the Google Benchmark programs in bench/" ON)
option(SFRDEM_NATIVE "Tune for the build machine (-march=native)" OFF)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(TBB REQUIRED)
if(SFRDEM_TSAN)
  message(STATUS "ThreadSanitizer build with the oneTBB of ${TBB_DIR}: unless it was built with the sanitizer "
                 "(tools/build-onetbb-tsan.sh), expect reports on oneTBB's own tasks")
endif()
find_package(OpenMP REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(spdlog REQUIRED)
find_package(CLI11 REQUIRED)
find_package(GTest REQUIRED)

# Warnings apply to our targets only (not to the libraries we include).
add_library(sfrdem_warnings INTERFACE)
target_compile_options(sfrdem_warnings INTERFACE -Wall -Wextra)

add_library(sfrdem_options INTERFACE)
target_link_libraries(sfrdem_options INTERFACE sfrdem_warnings)
if(SFRDEM_NATIVE)
  target_compile_options(sfrdem_options INTERFACE -march=native)
endif()
if(SFRDEM_SANITIZE)
  # -O1 keeps the physics tests fast enough under the sanitizers. The vptr check is off: oneTBB's flow
  # graph downcasts its own tasks in ways that check cannot follow across the uninstrumented libtbb.
  target_compile_options(sfrdem_options INTERFACE -fsanitize=address,undefined -fno-sanitize=vptr
                                                  -fno-omit-frame-pointer -fno-sanitize-recover=undefined -O1)
  target_link_options(sfrdem_options INTERFACE -fsanitize=address,undefined -fno-sanitize=vptr)
endif()
if(SFRDEM_TSAN)
  # The thread runtimes' own order is invisible to ThreadSanitizer in uninstrumented libraries: this
  # build wants a oneTBB built with the sanitizer (tools/build-onetbb-tsan.sh prints its -DTBB_DIR),
  # and engine/openmp_tsan_order.cpp states libgomp's fork, barrier and join.
  # -g1 (line tables) is all a report's stacks need, and compiles faster than Debug's -g.
  target_compile_options(sfrdem_options INTERFACE -fsanitize=thread -fno-omit-frame-pointer -O1 -g1)
  target_link_options(sfrdem_options INTERFACE -fsanitize=thread)
endif()

include(GNUInstallDirs)
# A library of the installed package, sfrdem::<folder>, with its headers under include/sfrdem/<folder>
# (included as "<folder>/name.hpp", as inside the project).
function(sfrdem_installed_library target folder)
  add_library(sfrdem::${folder} ALIAS ${target})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${folder})
  install(TARGETS ${target} EXPORT sfrdemTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(DIRECTORY ${CMAKE_SOURCE_DIR}/${folder}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/sfrdem/${folder}
          FILES_MATCHING PATTERN "*.hpp")
endfunction()

# The plots are drawn by matplotlib scripts kept beside the code that calls them. The program finds
# them in share/sfrdem/scripts beside itself (scenarios/comparison/run_report.cpp): this copies the
# calling folder's *.py there in the build folder, keeping their subfolders, and installs them there
# under the prefix.
function(sfrdem_plot_scripts)
  file(GLOB_RECURSE scripts RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.py)
  foreach(script ${scripts})
    configure_file(${script} ${CMAKE_BINARY_DIR}/share/sfrdem/scripts/${script} COPYONLY)
    get_filename_component(folder ${script} DIRECTORY)
    install(FILES ${script} DESTINATION ${CMAKE_INSTALL_DATADIR}/sfrdem/scripts/${folder})
  endforeach()
endfunction()

add_subdirectory(engine)
add_subdirectory(sfr)
add_subdirectory(measure)
add_subdirectory(io)
add_subdirectory(scenarios)
add_subdirectory(workflow)
add_subdirectory(app)

# `cmake --install build --prefix DIR`: the program, the libraries with their CMake package, the plot
# scripts (sfrdem_plot_scripts above), the examples, presets, campaigns and studies in
# the layout their relative paths expect, and the documentation.
install(EXPORT sfrdemTargets NAMESPACE sfrdem:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/sfrdem)
include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/sfrdemConfig.cmake.in ${CMAKE_BINARY_DIR}/sfrdemConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/sfrdem
                              PATH_VARS CMAKE_INSTALL_BINDIR)
write_basic_package_version_file(${CMAKE_BINARY_DIR}/sfrdemConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/sfrdemConfig.cmake ${CMAKE_BINARY_DIR}/sfrdemConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/sfrdem)
install(DIRECTORY campaigns studies examples DESTINATION ${CMAKE_INSTALL_DATADIR}/sfrdem)
file(GLOB SFRDEM_PRESETS RELATIVE ${CMAKE_SOURCE_DIR} CONFIGURE_DEPENDS scenarios/*/*.json)
foreach(preset ${SFRDEM_PRESETS})
  get_filename_component(folder ${preset} DIRECTORY)
  install(FILES ${preset} DESTINATION ${CMAKE_INSTALL_DATADIR}/sfrdem/${folder})
endforeach()
install(DIRECTORY python/sfrdem DESTINATION ${CMAKE_INSTALL_DATADIR}/sfrdem/python PATTERN __pycache__ EXCLUDE)
# The plot scripts import the package (sfrdem.plotting): the program puts share/sfrdem/python, the
# package's copy beside the scripts, on their PYTHONPATH, in the build folder as under the prefix.
file(GLOB SFRDEM_PYTHON_MODULES RELATIVE ${CMAKE_SOURCE_DIR}/python CONFIGURE_DEPENDS python/sfrdem/*.py)
foreach(module ${SFRDEM_PYTHON_MODULES})
  configure_file(python/${module} ${CMAKE_BINARY_DIR}/share/sfrdem/python/${module} COPYONLY)
endforeach()
install(DIRECTORY docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(FILES README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})

enable_testing()
add_subdirectory(tests)
if(SFRDEM_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
