# An example of thicken as a library, built against an installed thicken (not part of the main build):
#   cmake --install build --prefix /opt/thicken
#   cmake -S apps/examples -B build-example -DCMAKE_PREFIX_PATH=/opt/thicken && cmake --build build-example
cmake_minimum_required(VERSION 3.25)
project(thicken_example LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

find_package(thicken 0.1 REQUIRED)

add_executable(shear_in_code shear_in_code.cpp)
target_link_libraries(shear_in_code PRIVATE thicken::run thicken::engine thicken::analysis thicken::io)
