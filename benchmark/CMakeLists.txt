# Which benchmarks the default build ("all") makes: "all", or a list. The
# others stay targets to build by name. The test command (scripts/test.sh)
# builds only the two that render the manual's figures: each benchmark is
# long to compile, and the CI's time is shared by two presets.
set(PME_BENCHMARKS "all" CACHE STRING "Benchmarks built by default: all, or a ;-list of their names")
function(pme_add_benchmark name)
  if(PME_BENCHMARKS STREQUAL "all" OR name IN_LIST PME_BENCHMARKS)
    add_executable(${name} ${name}.cpp)
  else()
    add_executable(${name} EXCLUDE_FROM_ALL ${name}.cpp)
  endif()
  pme_warnings(${name})
  target_link_libraries(${name} PRIVATE Poisson_mesh_editing::Poisson_mesh_editing)
  # denoise_benchmark's are decided below, once its flags are known: with
  # OpenMP it defines _OPENMP, which Eigen tests, and cannot reuse them.
  if(NOT name STREQUAL denoise_benchmark)
    pme_precompiled_headers(${name})
  endif()
endfunction()

pme_add_benchmark(engine_benchmark)
pme_add_benchmark(morph_benchmark)
pme_add_benchmark(deform_benchmark)

# The denoising race: MeshSDFilter (headers, on OpenMesh) when both are installed.
pme_add_benchmark(denoise_benchmark)
find_package(OpenMesh CONFIG QUIET)
find_path(PME_MESHSDFILTER_INCLUDE MeshSDFilter/MeshNormalDenoising.h)
if(OpenMesh_FOUND AND PME_MESHSDFILTER_INCLUDE)
  find_package(OpenMP QUIET)
  target_compile_definitions(denoise_benchmark PRIVATE PME_HAVE_MESHSDFILTER)
  target_link_libraries(denoise_benchmark PRIVATE OpenMeshCore)
  if(OpenMP_CXX_FOUND) # MeshSDFilter's own build uses OpenMP: give it both cores
    target_compile_definitions(denoise_benchmark PRIVATE USE_OPENMP)
    target_link_libraries(denoise_benchmark PRIVATE OpenMP::OpenMP_CXX)
    set(denoise_benchmark_openmp ON)
  endif()
  message(STATUS "denoise_benchmark: racing MeshSDFilter")
else()
  message(STATUS "denoise_benchmark: MeshSDFilter or OpenMesh not found, racing smooth_shape only")
endif()
# The normal-filter peers: the Guided Denoising code (github.com/bldeng/GuidedDenoising,
# LGPL-3.0; not packaged): give its src/Denoising folder as PME_GUIDED_DENOISING_SOURCE and
# its algorithm classes are built headless (QtCore, OpenMesh) into the benchmark, which
# then races bilateral normal filtering, guided normal filtering and L0 minimization.
set(PME_GUIDED_DENOISING_SOURCE "" CACHE PATH "src/Denoising of a GuidedDenoising checkout (optional)")
if(PME_GUIDED_DENOISING_SOURCE)
  find_package(Qt5 COMPONENTS Core QUIET)
  if(OpenMesh_FOUND AND Qt5Core_FOUND AND EXISTS "${PME_GUIDED_DENOISING_SOURCE}/Algorithms/GuidedMeshNormalFiltering.cpp")
    set(gd "${PME_GUIDED_DENOISING_SOURCE}")
    add_library(pme_guided_denoising_peer STATIC EXCLUDE_FROM_ALL guided_denoising_peer.cpp
      ${gd}/datamanager.cpp ${gd}/parameterset.cpp ${gd}/Algorithms/MeshDenoisingBase.cpp
      ${gd}/Algorithms/BilateralNormalFilteringForMeshDenoising.cpp ${gd}/Algorithms/GuidedMeshNormalFiltering.cpp
      ${gd}/Algorithms/MeshDenoisingViaL0Minimization.cpp)
    target_include_directories(pme_guided_denoising_peer PRIVATE ${gd})
    target_link_libraries(pme_guided_denoising_peer PRIVATE Qt5::Core OpenMeshCore Eigen3::Eigen)
    target_compile_options(pme_guided_denoising_peer PRIVATE -w) # their code, their warnings
    target_compile_definitions(denoise_benchmark PRIVATE PME_HAVE_GUIDED_DENOISING)
    target_link_libraries(denoise_benchmark PRIVATE pme_guided_denoising_peer)
    message(STATUS "denoise_benchmark: racing the Guided Denoising code (BNF, GNF, L0)")
  else()
    message(WARNING "PME_GUIDED_DENOISING_SOURCE: needs OpenMesh, Qt5 Core and the code's src/Denoising folder")
  endif()
endif()
if(NOT denoise_benchmark_openmp)
  pme_precompiled_headers(denoise_benchmark)
endif()
pme_add_benchmark(merge_benchmark)
pme_add_benchmark(multires_benchmark)
