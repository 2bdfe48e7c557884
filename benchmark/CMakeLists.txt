function(pme_add_benchmark name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE Poisson_mesh_editing::Poisson_mesh_editing)
endfunction()

pme_add_benchmark(engine_benchmark)
pme_add_benchmark(morph_benchmark)
