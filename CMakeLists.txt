cmake_minimum_required(VERSION 3.16)
project(Poisson_mesh_editing VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

option(PME_BUILD_TESTS "Build the Catch2 tests" ${PROJECT_IS_TOP_LEVEL})
option(PME_BUILD_EXAMPLES "Build the examples and command-line tools" ${PROJECT_IS_TOP_LEVEL})
option(PME_BUILD_BENCHMARKS "Build the benchmark programs" ${PROJECT_IS_TOP_LEVEL})
option(PME_WITH_CHOLMOD "Use SuiteSparse CHOLMOD when found" ON)
option(PME_WITH_TBB "Use oneTBB for per-face loops when found" ON)
option(PME_WITH_PETSC "Offer the PETSc solver (MPI) in the tools when PETSc is found" ON)
# CGAL Lab with the Poisson editing plugin (cgal_lab/): on when Debian's
# libcgal-demo archive and Qt5 are here.
set(PME_CGAL_LAB_ARCHIVE "/usr/share/doc/libcgal-dev/demo.tar.gz" CACHE FILEPATH
    "The CGAL demo sources archive (Debian's libcgal-demo)")
set(pme_lab_default OFF)
if(PROJECT_IS_TOP_LEVEL AND EXISTS "${PME_CGAL_LAB_ARCHIVE}")
  find_package(Qt5 QUIET COMPONENTS OpenGL Script Widgets Svg)
  if(Qt5_FOUND)
    set(pme_lab_default ON)
  endif()
endif()
option(PME_CGAL_LAB "Build CGAL Lab with the Poisson editing plugin, and its headless check" ${pme_lab_default})
option(PME_WARNINGS_AS_ERRORS "Fail the build of the project's own programs on a compiler warning" OFF)
# The fuzz targets (fuzz/) as entry points of the test program, in the
# sanitizer preset (test/CMakeLists.txt, scripts/fuzz.sh). Every program of
# such a build, the precompiled headers' host included, is compiled with
# libFuzzer's coverage flag (the precompiled headers must fit), which
# instruments only the functions fuzz/coverage_allowlist.txt names.
option(PME_TEST_FUZZ_TARGETS "Add the fuzz targets to the test program (Clang, sanitizers)" OFF)
if(PME_TEST_FUZZ_TARGETS)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "PME_TEST_FUZZ_TARGETS needs Clang (libFuzzer); the compiler is ${CMAKE_CXX_COMPILER_ID}")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link "-fsanitize-coverage-allowlist=${PROJECT_SOURCE_DIR}/fuzz/coverage_allowlist.txt")
endif()

# Our own programs (tests, examples, benchmarks) compile with these warnings;
# CGAL, Eigen and Boost are system headers, so the warnings are about our code.
# -Wno-maybe-uninitialized: GCC 12 reports Eigen's own fixed-size SVD and
# matrix storage (JacobiSVD<Matrix3d>) as maybe uninitialized where it is
# inlined into our functions, at -O1 and -O2; a false positive we cannot fix.
function(pme_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>)
  if(PME_WARNINGS_AS_ERRORS)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

# CTest must be included before CGAL: CGAL's scripts otherwise declare
# BUILD_TESTING OFF and ctest finds no test.
if(PME_BUILD_TESTS)
  include(CTest)
endif()

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(PoissonMeshEditingDependencies)

add_library(Poisson_mesh_editing INTERFACE)
add_library(Poisson_mesh_editing::Poisson_mesh_editing ALIAS Poisson_mesh_editing)
target_include_directories(Poisson_mesh_editing INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_compile_features(Poisson_mesh_editing INTERFACE cxx_std_17)
pme_link_dependencies(Poisson_mesh_editing)
# The same name as the installed package's PETSc component
# (find_package(Poisson_mesh_editing COMPONENTS PETSc)), for a project that
# adds this one as a subdirectory.
if(PME_HAS_PETSC)
  add_library(pme_with_petsc INTERFACE)
  target_link_libraries(pme_with_petsc INTERFACE Poisson_mesh_editing PME::PETSc)
  add_library(Poisson_mesh_editing::PETSc ALIAS pme_with_petsc)
endif()

# ---- precompiled third-party headers for the project's own programs -------
# Every test, example, tool and benchmark parses the same CGAL, Eigen and
# Boost headers first: a good part of each compile (doc/layout.md). They are
# precompiled once per preset, in pme_pch, and every program reuses the
# result. Only the project's own build does this; the installed library is
# unchanged. -Winvalid-pch (an error with PME_WARNINGS_AS_ERRORS) reports a
# program whose flags do not fit the precompiled headers, which GCC would
# otherwise parse again silently. Not in it: Boost.Program_options (the tools
# define BOOST_PROGRAM_OPTIONS_DYN_LINK, which its headers test), PETSc (the
# tools only) and Catch2 (the tests only).
option(PME_PRECOMPILED_HEADERS "Precompile the third-party headers once for the project's own programs" ${PROJECT_IS_TOP_LEVEL})
if(PME_PRECOMPILED_HEADERS)
  set(pme_pch_headers
      <algorithm> <array> <cmath> <fstream> <functional> <iostream> <map> <memory> <sstream> <string>
      <unordered_map> <vector>
      <Eigen/Core> <Eigen/Geometry> <Eigen/LU> <Eigen/SVD> <Eigen/SparseCore> <Eigen/SparseCholesky>
      <CGAL/Exact_predicates_inexact_constructions_kernel.h> <CGAL/Surface_mesh.h>
      <CGAL/Named_function_parameters.h> <CGAL/boost/graph/named_params_helper.h> <CGAL/property_map.h>
      <CGAL/boost/graph/helpers.h> <CGAL/boost/graph/Euler_operations.h>
      <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
      <CGAL/AABB_tree.h> <CGAL/AABB_traits.h> <CGAL/AABB_triangle_primitive.h>
      <CGAL/boost/graph/IO/OFF.h>
      <boost/graph/dijkstra_shortest_paths.hpp> <boost/graph/compressed_sparse_row_graph.hpp>)
  if(PME_HAS_CHOLMOD)
    list(APPEND pme_pch_headers <Eigen/CholmodSupport>)
  endif()
  if(PME_HAS_TBB)
    list(APPEND pme_pch_headers <tbb/parallel_for.h> <tbb/blocked_range.h> <tbb/enumerable_thread_specific.h>)
  endif()
  file(WRITE "${CMAKE_CURRENT_BINARY_DIR}/pme_pch.cpp" "// The host of the precompiled headers (CMakeLists.txt).\n")
  add_library(pme_pch OBJECT "${CMAKE_CURRENT_BINARY_DIR}/pme_pch.cpp")
  target_link_libraries(pme_pch PRIVATE Poisson_mesh_editing::Poisson_mesh_editing)
  pme_warnings(pme_pch) # the same flags as the programs: -Wpedantic changes what GCC predefines
  target_precompile_headers(pme_pch PRIVATE ${pme_pch_headers})
endif()
# pme_precompiled_headers(target): the program reuses pme_pch's headers.
function(pme_precompiled_headers target)
  if(TARGET pme_pch)
    target_precompile_headers(${target} REUSE_FROM pme_pch)
    target_compile_options(${target} PRIVATE -Winvalid-pch)
  endif()
endfunction()

# ---- install and package export -------------------------------------------
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
install(DIRECTORY include/Poisson_mesh_editing DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS Poisson_mesh_editing EXPORT Poisson_mesh_editingTargets)
set(PME_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/Poisson_mesh_editing)
install(EXPORT Poisson_mesh_editingTargets NAMESPACE Poisson_mesh_editing::
        DESTINATION ${PME_CMAKE_DIR})
configure_package_config_file(cmake/Poisson_mesh_editingConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/Poisson_mesh_editingConfig.cmake INSTALL_DESTINATION ${PME_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/Poisson_mesh_editingConfigVersion.cmake
  COMPATIBILITY SameMajorVersion ARCH_INDEPENDENT)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/Poisson_mesh_editingConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/Poisson_mesh_editingConfigVersion.cmake
              cmake/PoissonMeshEditingDependencies.cmake
        DESTINATION ${PME_CMAKE_DIR})

# CGAL Lab first: its build is a chain of libraries, the application and
# the plugin; started first, the rest of the build fills the other cores
# around it instead of waiting at the end for its last file.
if(PME_CGAL_LAB)
  add_subdirectory(cgal_lab)
endif()
if(PME_BUILD_TESTS AND BUILD_TESTING)
  add_subdirectory(test)
endif()
if(PME_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(PME_BUILD_BENCHMARKS)
  add_subdirectory(benchmark)
endif()
