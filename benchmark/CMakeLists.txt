function(pme_add_benchmark name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE Poisson_mesh_editing::Poisson_mesh_editing)
endfunction()

pme_add_benchmark(engine_benchmark)
pme_add_benchmark(morph_benchmark)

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
  endif()
  message(STATUS "denoise_benchmark: racing MeshSDFilter")
else()
  message(STATUS "denoise_benchmark: MeshSDFilter or OpenMesh not found, racing smooth_shape only")
endif()
