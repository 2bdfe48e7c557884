# A project outside the source tree that uses the installed package.
cmake_minimum_required(VERSION 3.16)
project(pme_consumer CXX)
find_package(Poisson_mesh_editing CONFIG REQUIRED)
add_executable(pme_consumer main.cpp)
target_link_libraries(pme_consumer PRIVATE Poisson_mesh_editing::Poisson_mesh_editing)
