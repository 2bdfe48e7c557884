find_package(Catch2 2.13 REQUIRED)
find_package(OpenMesh CONFIG QUIET) # CONFIG: CGAL puts its own FindOpenMesh on the module path

# One object library for Catch2's main: compiled once, shared by every test.
# At -O0 (the last -O wins) in every build type: it is Catch2's runner, whose
# speed no test depends on, and it compiles in half the time of -O3
# (doc/layout.md).
add_library(pme_catch_main OBJECT catch_main.cpp)
target_link_libraries(pme_catch_main PUBLIC Catch2::Catch2)
target_compile_options(pme_catch_main PRIVATE -O0)

# Where the project's shared test data lives (skipped cleanly when absent).
# PME_DATA_DIR in the environment overrides it at run time.
get_filename_component(PME_DEFAULT_DATA_DIR "${PROJECT_SOURCE_DIR}/../shared/data" ABSOLUTE)

# The Catch2 tests: one program whose sources are compiled as two unity
# batches (each source keeps its helpers in its own namespace): parsing
# Catch2, CGAL and Eigen, and instantiating the algorithms, is paid once per
# batch, not once per source (doc/layout.md). -DPME_TEST_UNITY=OFF compiles
# them one by one (a faster rebuild after editing one file). Each source is its own ctest
# entry, run by its file-name tag (Catch2's -#).
option(PME_TEST_UNITY "Compile the test sources as two unity batches" ON)
# The two batches, named (CMake's GROUP mode) rather than cut every N
# files: with a batch size, a ninth source became a batch of its own and
# instantiated the four algorithms again (doc/layout.md has the figures).
# In this order the two take about as long to compile.
set(pme_test_batch_a test_merging.cpp test_interpolation.cpp test_engine_errors.cpp test_rotation_tools.cpp)
set(pme_test_batch_b test_engine.cpp test_denoising.cpp test_deformation.cpp test_files.cpp)
set(pme_test_sources ${pme_test_batch_a} ${pme_test_batch_b})
# The fuzz targets (fuzz/) as entry points of this program, in the sanitizer
# preset (PME_TEST_FUZZ_TARGETS, CMakeLists.txt): `pme_tests
# --fuzz=fuzz_readers ...` runs libFuzzer on one of them (scripts/fuzz.sh).
# In the batches that instantiate the same readers and algorithms, they cost
# a fraction of the programs of their own they were (doc/layout.md).
set(pme_fuzz_sources "")
if(PME_TEST_FUZZ_TARGETS)
  set(pme_fuzzer_name libclang_rt.fuzzer_no_main-${CMAKE_SYSTEM_PROCESSOR}.a)
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=${pme_fuzzer_name}
                  OUTPUT_VARIABLE pme_fuzzer_library OUTPUT_STRIP_TRAILING_WHITESPACE)
  if(NOT EXISTS "${pme_fuzzer_library}")
    message(FATAL_ERROR "PME_TEST_FUZZ_TARGETS: libFuzzer's ${pme_fuzzer_name} not found (Debian's libclang-rt-14-dev)")
  endif()
  # the merge beside the merging tests, the rest beside the files' and engine's
  set(pme_fuzz_batch_a "${PROJECT_SOURCE_DIR}/fuzz/fuzz_algorithms_merge.cpp")
  set(pme_fuzz_batch_b "${PROJECT_SOURCE_DIR}/fuzz/fuzz_readers.cpp" "${PROJECT_SOURCE_DIR}/fuzz/fuzz_algorithms.cpp")
  list(APPEND pme_test_batch_a ${pme_fuzz_batch_a})
  list(APPEND pme_test_batch_b ${pme_fuzz_batch_b})
  set(pme_fuzz_sources ${pme_fuzz_batch_a} ${pme_fuzz_batch_b})
endif()
# The CGAL Lab check's comparisons (hidden test cases that
# test/tools/test_cgal_lab.sh runs around the session; no ctest entry of
# their own): in the first batch, the lighter one, which already
# instantiates the merge and the interpolation they call.
set(pme_hidden_test_sources "")
if(PME_CGAL_LAB)
  set(pme_hidden_test_sources test_cgal_lab_check.cpp)
  list(APPEND pme_test_batch_a test_cgal_lab_check.cpp)
endif()
add_executable(pme_tests ${pme_test_sources} ${pme_hidden_test_sources} ${pme_fuzz_sources}
               $<TARGET_OBJECTS:pme_catch_main>)
if(PME_TEST_FUZZ_TARGETS)
  target_compile_definitions(pme_catch_main PRIVATE PME_TEST_FUZZ_TARGETS)
  target_link_libraries(pme_tests PRIVATE "${pme_fuzzer_library}")
endif()
pme_warnings(pme_tests)
pme_precompiled_headers(pme_tests)
# At -O2 in the release build (the level Debian builds its packages at):
# the tests' arithmetic is the same as at -O3 (no -ffast-math, so no
# reordering), and they compile in less time (doc/layout.md). The tools,
# examples and benchmarks keep -O3.
target_compile_options(pme_tests PRIVATE $<$<CONFIG:Release>:-O2>)
target_link_libraries(pme_tests PRIVATE Poisson_mesh_editing::Poisson_mesh_editing Catch2::Catch2)
target_compile_definitions(pme_tests PRIVATE "PME_DEFAULT_DATA_DIR=\"${PME_DEFAULT_DATA_DIR}\"")
if(OpenMesh_FOUND)
  target_compile_definitions(pme_tests PRIVATE PME_TEST_OPENMESH)
  target_link_libraries(pme_tests PRIVATE OpenMeshCore)
endif()
option(PME_TEST_ALL_MESH_TYPES "Run the mesh-generic tests on every mesh type (OFF: Surface_mesh only)" ON)
if(NOT PME_TEST_ALL_MESH_TYPES)
  target_compile_definitions(pme_tests PRIVATE PME_TEST_ONE_MESH_TYPE)
endif()
if(PME_TEST_UNITY)
  set_target_properties(pme_tests PROPERTIES UNITY_BUILD ON UNITY_BUILD_MODE GROUP)
  set_source_files_properties(${pme_test_batch_a} PROPERTIES UNITY_GROUP batch_a)
  set_source_files_properties(${pme_test_batch_b} PROPERTIES UNITY_GROUP batch_b)
endif()
foreach(source ${pme_test_sources})
  get_filename_component(name ${source} NAME_WE)
  add_test(NAME ${name} COMMAND pme_tests "-#" "[#${name}]")
endforeach()

# Mistakes that must not compile, each with one message of ours: a target
# outside `all`, built by the test (compile_errors.sh), which expects the
# build to fail with those messages and no other error. In the release
# tree only: the messages do not depend on the build type.
if(CMAKE_BUILD_TYPE STREQUAL "Release")
  add_library(pme_compile_errors OBJECT EXCLUDE_FROM_ALL compile_errors.cpp)
  target_link_libraries(pme_compile_errors PRIVATE Poisson_mesh_editing)
  target_compile_options(pme_compile_errors PRIVATE -fsyntax-only)
  add_test(NAME compile_errors COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/compile_errors.sh ${CMAKE_BINARY_DIR})
  set_tests_properties(compile_errors PROPERTIES COST 1000) # the longest: started first
endif()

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
  # the PETSc solver, on one process and under MPI on two
  if(PME_HAS_PETSC AND MPIEXEC_EXECUTABLE)
    add_test(NAME tool_petsc_mpi COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tools/test_petsc_mpi.sh
             $<TARGET_FILE:pme_denoise> $<TARGET_FILE:pme_compare> $<TARGET_FILE:pme_generate> ${MPIEXEC_EXECUTABLE})
  endif()
  add_test(NAME tool_real_files COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tools/test_real_files.sh
           $<TARGET_FILE:pme_denoise> $<TARGET_FILE:pme_morph> $<TARGET_FILE:pme_compare> $<TARGET_FILE:pme_generate>
           $<TARGET_FILE:pme_merge> $<TARGET_FILE:pme_deform>)
  set_tests_properties(tool_real_files PROPERTIES ENVIRONMENT "PME_DATA_DIR=${PME_DEFAULT_DATA_DIR}")
  add_test(NAME tool_hostile_inputs COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tools/test_hostile_inputs.sh
           $<TARGET_FILE:pme_denoise> $<TARGET_FILE:pme_morph> $<TARGET_FILE:pme_compare> $<TARGET_FILE:pme_generate>
           $<TARGET_FILE:pme_merge> $<TARGET_FILE:pme_deform>)
endif()
