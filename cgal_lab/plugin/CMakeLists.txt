# The Poisson editing plugin, built inside CGAL Lab's own build (the
# configure step of cgal_lab/CMakeLists.txt adds this folder to the unpacked
# demo's Plugins/), with its macros and its scene items.
include(polyhedron_demo_macros)
if(NOT TARGET Poisson_mesh_editing::Poisson_mesh_editing)
  # The library, with its optional CHOLMOD and TBB, as for any user project.
  add_subdirectory("${PME_SOURCE_DIR}" "${CMAKE_BINARY_DIR}/poisson_mesh_editing" EXCLUDE_FROM_ALL)
endif()
polyhedron_demo_plugin(poisson_editing_plugin Poisson_editing_plugin Scene_poisson_handle_item.h
                       Scene_poisson_preview_item.h
                       KEYWORDS PoissonEditing)
target_link_libraries(poisson_editing_plugin PUBLIC scene_surface_mesh_item scene_selection_item
                                                    Poisson_mesh_editing::Poisson_mesh_editing)
# CGAL Lab's own code is built at -O1 (cgal_lab/CMakeLists.txt); the plugin
# runs the library's solves and keeps -O3 (the last -O on the line wins).
target_compile_options(poisson_editing_plugin PRIVATE -O3 -Wall -Wextra -Wno-maybe-uninitialized)
# CGAL Lab loads plugins from the folders of Plugins/ next to its executable.
set_target_properties(poisson_editing_plugin PROPERTIES
  LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/Plugins/Poisson_editing")
