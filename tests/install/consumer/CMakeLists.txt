# A project that uses an installed rmdf: find_package(rmdf CONFIG REQUIRED), link rmdf::api.
cmake_minimum_required(VERSION 3.18)
project(rmdf_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(rmdf 0.1 CONFIG REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE rmdf::api)
