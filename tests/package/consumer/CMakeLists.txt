# A project outside the wpg tree that uses the installed package.
cmake_minimum_required(VERSION 3.25)
project(wpg_consumer LANGUAGES CXX)
find_package(wpg 0.1 REQUIRED)
add_executable(wpg_consumer main.cpp)
target_link_libraries(wpg_consumer PRIVATE wpg::planner)
