# A project outside fetrans, as a pipeline engineer would write it.
cmake_minimum_required(VERSION 3.18)
project(fetrans_consumer LANGUAGES CXX)
find_package(fetrans REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE fetrans::fetrans_io)
