# A robot program outside the rumex tree: it finds the installed package and
# links the planner and the NMPC controller with the generated paper model.
cmake_minimum_required(VERSION 3.25)
project(robot_loop LANGUAGES C CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(rumex 0.1 REQUIRED)

add_executable(robot_loop robot_loop.cpp)
target_link_libraries(robot_loop PRIVATE rumex::dtsp rumex::nmpc rumex::generated_unicycle)

# The same loop with a map that is incomplete: weeds found on the way.
add_executable(live_loop live_loop.cpp)
target_link_libraries(live_loop PRIVATE rumex::dtsp rumex::mission rumex::generated_unicycle)
