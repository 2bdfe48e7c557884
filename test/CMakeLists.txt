find_package(Catch2 2.13 REQUIRED)
find_package(OpenMesh CONFIG QUIET) # CONFIG: CGAL puts its own FindOpenMesh on the module path

# One object library for Catch2's main: compiled once, shared by every test.
add_library(pme_catch_main OBJECT catch_main.cpp)
target_link_libraries(pme_catch_main PUBLIC Catch2::Catch2)

# Where the project's shared test data lives (skipped cleanly when absent).
# PME_DATA_DIR in the environment overrides it at run time.
get_filename_component(PME_DEFAULT_DATA_DIR "${PROJECT_SOURCE_DIR}/../shared/data" ABSOLUTE)

function(pme_add_test name)
  add_executable(${name} ${name}.cpp $<TARGET_OBJECTS:pme_catch_main>)
  pme_warnings(${name})
  target_link_libraries(${name} PRIVATE Poisson_mesh_editing::Poisson_mesh_editing Catch2::Catch2)
  target_compile_definitions(${name} PRIVATE "PME_DEFAULT_DATA_DIR=\"${PME_DEFAULT_DATA_DIR}\"")
  if(OpenMesh_FOUND)
    target_compile_definitions(${name} PRIVATE PME_TEST_OPENMESH)
    target_link_libraries(${name} PRIVATE OpenMeshCore)
  endif()
  add_test(NAME ${name} COMMAND ${name})
endfunction()

pme_add_test(test_rotation_tools)
pme_add_test(test_engine)
pme_add_test(test_engine_errors)
pme_add_test(test_interpolation)
pme_add_test(test_denoising)
pme_add_test(test_deformation)
pme_add_test(test_merging)

# The command-line tools through their command lines.
if(PME_BUILD_EXAMPLES)
  add_test(NAME tool_pme_morph COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tools/test_pme_morph.sh $<TARGET_FILE:pme_morph>)
  add_test(NAME tool_pme_denoise COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tools/test_pme_denoise.sh
           $<TARGET_FILE:pme_denoise> $<TARGET_FILE:pme_compare>)
  add_test(NAME tool_pme_generate COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tools/test_pme_generate.sh
           $<TARGET_FILE:pme_generate>)
  add_test(NAME tool_pme_merge COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tools/test_pme_merge.sh $<TARGET_FILE:pme_merge>)
  add_test(NAME tool_pme_deform COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tools/test_pme_deform.sh
           $<TARGET_FILE:pme_deform> $<TARGET_FILE:pme_compare>)
  add_test(NAME tool_hostile_inputs COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tools/test_hostile_inputs.sh
           $<TARGET_FILE:pme_denoise> $<TARGET_FILE:pme_morph> $<TARGET_FILE:pme_compare> $<TARGET_FILE:pme_generate>
           $<TARGET_FILE:pme_merge> $<TARGET_FILE:pme_deform>)
endif()
