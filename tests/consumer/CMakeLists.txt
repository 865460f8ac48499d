cmake_minimum_required(VERSION 3.25)
project(consumer CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(imbbop REQUIRED)
add_executable(c main.cc)
target_link_libraries(c PRIVATE imbbop::imbbop)  # the umbrella: every layer
