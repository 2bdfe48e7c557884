find_package(Boost REQUIRED COMPONENTS program_options)

# The tools that solve offer --solver petsc when PETSc is found (below).
set(pme_petsc_tools pme_morph pme_denoise pme_deform pme_merge)
function(pme_add_example name)
  add_executable(${name} ${name}.cpp)
  pme_warnings(${name})
  # PETSc's compile flags (-D_FORTIFY_SOURCE=2) do not fit the precompiled
  # headers: the tools that link it parse their headers themselves.
  if(NOT (PME_HAS_PETSC AND name IN_LIST pme_petsc_tools))
    pme_precompiled_headers(${name})
  endif()
  target_link_libraries(${name} PRIVATE Poisson_mesh_editing::Poisson_mesh_editing)
endfunction()

# Complete programs of the user manual (the demo runs them from the release
# preset; the sanitizer preset, which runs only the tools, leaves them out).
option(PME_BUILD_MANUAL_EXAMPLES "Build the user manual's example programs" ON)
if(PME_BUILD_MANUAL_EXAMPLES)
  pme_add_example(engine_reconstruct)
  pme_add_example(interpolate_two_shapes)
  pme_add_example(local_morph)
  pme_add_example(denoise_mesh)
  pme_add_example(deform_bar)
  pme_add_example(merge_parts)
endif()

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
if(PME_HAS_PETSC)
  foreach(tool ${pme_petsc_tools})
    target_link_libraries(${tool} PRIVATE PME::PETSc)
  endforeach()
endif()
