# A tiny outside project that uses the installed package through find_package().
cmake_minimum_required(VERSION 3.16)
project(Surface_map_topology_consumer LANGUAGES CXX)
find_package(Surface_map_topology REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE CGAL::Surface_map_topology CGAL::CGAL Eigen3::Eigen)
