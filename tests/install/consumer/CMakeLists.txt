# A project outside sfrdem that uses its installed CMake package (tests/install/check_install.sh).
cmake_minimum_required(VERSION 3.20)
project(sfrdem_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(sfrdem 0.1 REQUIRED)
add_executable(two_spheres two_spheres.cpp)
target_link_libraries(two_spheres PRIVATE sfrdem::engine sfrdem::io)
