# CGAL Lab (CGAL 5.5's Polyhedron demo) with the Poisson editing plugin.
#
# Debian's libcgal-demo ships the demo's sources as an archive. At configure
# time its demo/Polyhedron folder is unpacked into the build tree (nothing
# of it is in this repository) and a Plugins/Poisson_editing folder that
# adds cgal_lab/plugin is written into it. The target `cgal_lab` then
# configures and builds, as an external project, only what the plugin and a
# session need: the application and ours, and for use with a mouse CGAL
# Lab's OFF reader and selection plugin (PME_CGAL_LAB_USER_PLUGINS).
# The headless check's comparisons are hidden test cases of the test
# program (test/test_cgal_lab_check.cpp).
include(ExternalProject)

set(lab_src "${CMAKE_CURRENT_BINARY_DIR}/src")
set(lab_demo "${lab_src}/demo/Polyhedron")
if(NOT EXISTS "${lab_demo}/CMakeLists.txt")
  file(MAKE_DIRECTORY "${lab_src}")
  execute_process(COMMAND tar -xzf "${PME_CGAL_LAB_ARCHIVE}" demo/Polyhedron
                  WORKING_DIRECTORY "${lab_src}" RESULT_VARIABLE untar)
  if(NOT untar EQUAL 0)
    message(FATAL_ERROR "cannot unpack demo/Polyhedron from ${PME_CGAL_LAB_ARCHIVE}")
  endif()
endif()
file(MAKE_DIRECTORY "${lab_demo}/Plugins/Poisson_editing")
file(WRITE "${lab_demo}/Plugins/Poisson_editing/CMakeLists.txt"
     "# Written by Poisson_mesh_editing's cgal_lab/CMakeLists.txt.\n"
     "add_subdirectory(\"${CMAKE_CURRENT_SOURCE_DIR}/plugin\" poisson_editing_plugin)\n")

# With make, $(MAKE): the sub-build shares the outer build's -j.
if(CMAKE_GENERATOR MATCHES "Make")
  set(lab_build $(MAKE))
else()
  set(lab_build ${CMAKE_COMMAND} --build . --target)
endif()
# What a person with a mouse needs besides our plugin: CGAL Lab's OFF reader
# (File > Open) and its selection plugin. The headless check loads its
# meshes and makes its selections through our plugin's script slots, and
# the test command leaves these out (with the items they need, minutes of
# compiling).
option(PME_CGAL_LAB_USER_PLUGINS "Also build CGAL Lab's OFF reader and selection plugin (for use with a mouse)" ON)
set(lab_user_plugins "")
if(PME_CGAL_LAB_USER_PLUGINS)
  set(lab_user_plugins off_plugin selection_plugin)
endif()
set(PME_CGAL_LAB_DIR "${CMAKE_CURRENT_BINARY_DIR}/build" CACHE INTERNAL "CGAL Lab's build folder")
ExternalProject_Add(cgal_lab
  SOURCE_DIR "${lab_demo}"
  BINARY_DIR "${PME_CGAL_LAB_DIR}"
  # CGAL Lab's own code at -O1: less compiling than its -O3 (doc/layout.md),
  # and its time is in OpenGL. Our plugin, which runs the library, keeps -O3
  # (cgal_lab/plugin/CMakeLists.txt).
  CMAKE_ARGS -DCMAKE_BUILD_TYPE=Release "-DCMAKE_CXX_FLAGS_RELEASE=-O1 -DNDEBUG" -DBUILD_TESTING=OFF
             -DPME_SOURCE_DIR=${PROJECT_SOURCE_DIR} -DPME_WITH_CHOLMOD=${PME_WITH_CHOLMOD} -DPME_WITH_TBB=${PME_WITH_TBB}
  BUILD_COMMAND ${lab_build} Polyhedron_3 poisson_editing_plugin ${lab_user_plugins}
  INSTALL_COMMAND ""
  # Our headers and the plugin change: let the sub-build decide what is new.
  BUILD_ALWAYS ON)

if(PME_BUILD_TESTS AND BUILD_TESTING)
  find_program(PME_XVFB_RUN xvfb-run)
  find_program(PME_CONVERT convert)
  # Beside build/fig-check, where the test command renders the figures.
  set(PME_CGAL_LAB_CHECK_DIR "${PROJECT_SOURCE_DIR}/build/cgal-lab-check" CACHE PATH
      "Where cgal_lab_check leaves its results, screenshots and drag timing")
  if(PME_XVFB_RUN AND PME_CONVERT)
    add_test(NAME cgal_lab_check
             COMMAND bash ${PROJECT_SOURCE_DIR}/test/tools/test_cgal_lab.sh "${PME_CGAL_LAB_DIR}/Polyhedron_3"
                     $<TARGET_FILE:pme_tests> ${CMAKE_CURRENT_SOURCE_DIR}/check/session.js
                     ${PME_CGAL_LAB_CHECK_DIR})
    set_tests_properties(cgal_lab_check PROPERTIES TIMEOUT 900 RUN_SERIAL ON)
  else()
    message(WARNING "cgal_lab_check needs xvfb-run and ImageMagick's convert: not added")
  endif()
endif()
