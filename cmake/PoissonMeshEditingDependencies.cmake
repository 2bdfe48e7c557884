# Finds what the library needs and defines pme_link_dependencies(target).
# Used by the build tree and, installed, by Poisson_mesh_editingConfig.cmake,
# so that a consumer gets exactly the same dependencies.
include_guard(GLOBAL)

find_package(CGAL REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
include(CGAL_Eigen3_support)
if(NOT TARGET CGAL::Eigen3_support)
  message(FATAL_ERROR "Poisson_mesh_editing needs CGAL::Eigen3_support (Eigen 3.3 or later)")
endif()

if(NOT DEFINED PME_WITH_CHOLMOD)
  set(PME_WITH_CHOLMOD ON)
endif()
set(PME_HAS_CHOLMOD OFF)
if(PME_WITH_CHOLMOD)
  find_path(PME_CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse)
  find_library(PME_CHOLMOD_LIBRARY cholmod)
  # SuiteSparse's memory functions (the library wraps them, see
  # Automatic_solver_traits.h) are in its configuration library.
  find_library(PME_SUITESPARSECONFIG_LIBRARY suitesparseconfig)
  if(PME_CHOLMOD_INCLUDE_DIR AND PME_CHOLMOD_LIBRARY AND PME_SUITESPARSECONFIG_LIBRARY)
    set(PME_HAS_CHOLMOD ON)
    if(NOT TARGET PME::CHOLMOD)
      add_library(PME::CHOLMOD INTERFACE IMPORTED)
      set_target_properties(PME::CHOLMOD PROPERTIES
        INTERFACE_INCLUDE_DIRECTORIES "${PME_CHOLMOD_INCLUDE_DIR}"
        INTERFACE_LINK_LIBRARIES "${PME_CHOLMOD_LIBRARY};${PME_SUITESPARSECONFIG_LIBRARY}"
        INTERFACE_COMPILE_DEFINITIONS "PME_HAS_CHOLMOD")
    endif()
  endif()
endif()
if(NOT DEFINED PME_WITH_TBB)
  set(PME_WITH_TBB ON)
endif()
set(PME_HAS_TBB OFF)
if(PME_WITH_TBB)
  find_package(TBB CONFIG QUIET)
  if(TARGET TBB::tbb)
    set(PME_HAS_TBB ON)
  endif()
endif()
# PETSc (optional, Debian's petsc-dev): the PME::PETSc target, for the
# programs that offer the PETSc solver (the tools); it defines PME_HAS_PETSC
# and brings PETSc and MPI. The library target does not link it: a program
# that includes Petsc_solver_traits.h links PME::PETSc (or PETSc and MPI) itself.
if(NOT DEFINED PME_WITH_PETSC)
  set(PME_WITH_PETSC ON)
endif()
set(PME_HAS_PETSC OFF)
if(PME_WITH_PETSC)
  find_package(PkgConfig QUIET)
  if(PkgConfig_FOUND)
    pkg_check_modules(PME_PETSC QUIET IMPORTED_TARGET petsc)
  endif()
  if(PME_PETSC_FOUND)
    find_package(MPI QUIET COMPONENTS CXX)
  endif()
  if(PME_PETSC_FOUND AND TARGET MPI::MPI_CXX)
    set(PME_HAS_PETSC ON)
    if(NOT TARGET PME::PETSc)
      add_library(PME::PETSc INTERFACE IMPORTED)
      set_target_properties(PME::PETSc PROPERTIES
        INTERFACE_LINK_LIBRARIES "PkgConfig::PME_PETSC;MPI::MPI_CXX"
        INTERFACE_COMPILE_DEFINITIONS "PME_HAS_PETSC")
    endif()
  endif()
endif()
message(STATUS "Poisson_mesh_editing: CHOLMOD ${PME_HAS_CHOLMOD}, TBB ${PME_HAS_TBB}, PETSc ${PME_HAS_PETSC}")

function(pme_link_dependencies target)
  target_link_libraries(${target} INTERFACE CGAL::CGAL CGAL::Eigen3_support)
  if(PME_HAS_CHOLMOD)
    # Build tree only: the installed config re-finds CHOLMOD and links it.
    target_link_libraries(${target} INTERFACE $<BUILD_INTERFACE:PME::CHOLMOD>)
  endif()
  if(PME_HAS_TBB)
    target_link_libraries(${target} INTERFACE $<BUILD_INTERFACE:TBB::tbb>)
    target_compile_definitions(${target} INTERFACE $<BUILD_INTERFACE:PME_HAS_TBB>)
  endif()
endfunction()
