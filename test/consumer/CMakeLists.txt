# A project outside the source tree that uses the installed package; with
# -DPME_CONSUMER_PETSC=ON, through its PETSc component (one program either
# way: it runs the default solver, and PETSc's when asked).
cmake_minimum_required(VERSION 3.16)
project(pme_consumer CXX)
option(PME_CONSUMER_PETSC "Link the program with the package's PETSc component" OFF)
add_executable(pme_consumer main.cpp)
if(PME_CONSUMER_PETSC)
  find_package(Poisson_mesh_editing CONFIG REQUIRED COMPONENTS PETSc)
  target_link_libraries(pme_consumer PRIVATE Poisson_mesh_editing::PETSc)
else()
  find_package(Poisson_mesh_editing CONFIG REQUIRED)
  target_link_libraries(pme_consumer PRIVATE Poisson_mesh_editing::Poisson_mesh_editing)
endif()
