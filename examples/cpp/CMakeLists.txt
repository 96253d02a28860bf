# Programs that use the installed alphadecomp package, and nothing else.
cmake_minimum_required(VERSION 3.20)
project(alphadecomp_example LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(alphadecomp REQUIRED COMPONENTS tools)
# The pipeline alone.
add_executable(decompose_example main.cpp)
target_link_libraries(decompose_example alphadecomp::alphadecomp)
# Its pictures and demo shapes too.
add_executable(draw_example draw.cpp)
target_link_libraries(draw_example alphadecomp::tools)
