function(pme_add_example name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE Poisson_mesh_editing::Poisson_mesh_editing)
endfunction()

pme_add_example(engine_reconstruct)
