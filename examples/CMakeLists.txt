find_package(Boost REQUIRED COMPONENTS program_options)

function(pme_add_example name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE Poisson_mesh_editing::Poisson_mesh_editing)
endfunction()

# Complete programs of the user manual.
pme_add_example(engine_reconstruct)
pme_add_example(interpolate_two_shapes)
pme_add_example(local_morph)
pme_add_example(denoise_mesh)
pme_add_example(deform_bar)
pme_add_example(merge_parts)

# Command-line tools.
pme_add_example(pme_morph)
target_link_libraries(pme_morph PRIVATE Boost::program_options)
pme_add_example(pme_denoise)
target_link_libraries(pme_denoise PRIVATE Boost::program_options)
pme_add_example(pme_compare)
pme_add_example(pme_generate)
pme_add_example(pme_deform)
target_link_libraries(pme_deform PRIVATE Boost::program_options)
pme_add_example(pme_merge)
target_link_libraries(pme_merge PRIVATE Boost::program_options)
