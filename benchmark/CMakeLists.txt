# Which benchmarks the default build ("all") makes: "all", or a list. The
# others stay targets to build by name. The test command (scripts/test.sh)
# builds only the two that render the manual's figures: each benchmark is a
# minute of compiling, and the CI's 25 minutes are shared by two presets.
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
if(NOT denoise_benchmark_openmp)
  pme_precompiled_headers(denoise_benchmark)
endif()
pme_add_benchmark(merge_benchmark)
pme_add_benchmark(multires_benchmark)
