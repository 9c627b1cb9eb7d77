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
option(SFRDEM_BUILD_BENCH "Build the Google Benchmark programs in bench/" ON)
option(SFRDEM_NATIVE "Tune for the build machine (-march=native)" OFF)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(TBB REQUIRED)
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

# The git revision goes into every manifest so that a result can be traced to its code.
execute_process(COMMAND git rev-parse --short=12 HEAD WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
                OUTPUT_VARIABLE SFRDEM_GIT_REVISION OUTPUT_STRIP_TRAILING_WHITESPACE
                ERROR_QUIET)
if(NOT SFRDEM_GIT_REVISION)
  set(SFRDEM_GIT_REVISION "unknown")
endif()

add_subdirectory(engine)
add_subdirectory(sfr)
add_subdirectory(measure)
add_subdirectory(io)
add_subdirectory(scenarios)
add_subdirectory(app)

enable_testing()
add_subdirectory(tests)
if(SFRDEM_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
