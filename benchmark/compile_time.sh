#!/usr/bin/env bash
# Compile time of our algorithm headers beside CGAL's, side by side: one
# translation unit that includes and instantiates three of our algorithms
# (deformation, denoising, interpolation) on a Surface_mesh, one that does
# the same with three of CGAL's (Surface_mesh_deformation, smooth_shape,
# fair), both with the release flags (-O2, -std=c++17) and our warnings.
# Prints seconds and peak memory of each and their ratio (ours / CGAL's).
#   benchmark/compile_time.sh [repeats]      (default 3; the best run counts)
set -euo pipefail
cd "$(dirname "$0")/.."
repeats=${1:-3}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cxx=${CXX:-g++}
flags=(-std=c++17 -O2 -DNDEBUG -DCGAL_EIGEN3_ENABLED -Iinclude -I/usr/include/eigen3 -Wall -Wextra -Wpedantic
       -Wno-maybe-uninitialized -c)
cat > "$work/ours.cpp" <<'CPP'
#include <Poisson_mesh_editing/Poisson_deformation.h>
#include <Poisson_mesh_editing/Poisson_shape_interpolator.h>
#include <Poisson_mesh_editing/denoise_by_normals.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
using Mesh = CGAL::Surface_mesh<CGAL::Exact_predicates_inexact_constructions_kernel::Point_3>;
namespace PME = Poisson_mesh_editing;
void run(Mesh& m, const Mesh& target, const std::vector<Mesh::Vertex_index>& fixed,
         const std::vector<Mesh::Vertex_index>& handle, const Eigen::Matrix4d& T)
{
  PME::deform_by_boundary_conditions(m, fixed, handle, T);
  PME::denoise_by_normals(m);
  Mesh out = m;
  PME::interpolate_shapes(m, target, 0.5, out);
}
CPP
cat > "$work/cgal.cpp" <<'CPP'
#include <CGAL/Surface_mesh_deformation.h>
#include <CGAL/Polygon_mesh_processing/smooth_shape.h>
#include <CGAL/Polygon_mesh_processing/fair.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
using Mesh = CGAL::Surface_mesh<CGAL::Exact_predicates_inexact_constructions_kernel::Point_3>;
void run(Mesh& m, const std::vector<Mesh::Vertex_index>& fixed, const std::vector<Mesh::Vertex_index>& handle)
{
  CGAL::Surface_mesh_deformation<Mesh> d(m);
  d.insert_roi_vertices(fixed.begin(), fixed.end());
  d.insert_control_vertices(handle.begin(), handle.end());
  d.preprocess();
  d.deform(5, 1e-4);
  CGAL::Polygon_mesh_processing::smooth_shape(m, 1e-4);
  CGAL::Polygon_mesh_processing::fair(m, handle);
}
CPP
measure() { # prints "seconds peak_MB" of the fastest of the runs
  local best="" mem=""
  for _ in $(seq "$repeats"); do
    local out
    out=$( { /usr/bin/time -f "%e %M" "$cxx" "${flags[@]}" "$1" -o "$work/x.o" >/dev/null; } 2>&1 | tail -1)
    local s=${out% *} m=${out#* }
    if [ -z "$best" ] || awk "BEGIN{exit !($s < $best)}"; then best=$s; mem=$m; fi
  done
  echo "$best $((mem / 1024))"
}
read -r ours_s ours_m < <(measure "$work/ours.cpp")
read -r cgal_s cgal_m < <(measure "$work/cgal.cpp")
printf 'ours (deformation + denoising + interpolation): %s s, %s MB\n' "$ours_s" "$ours_m"
printf 'CGAL (Surface_mesh_deformation + smooth_shape + fair): %s s, %s MB\n' "$cgal_s" "$cgal_m"
awk -v a="$ours_s" -v b="$cgal_s" 'BEGIN{printf "ratio ours / CGAL: %.2f (target at most 1.20)\n", a / b}'
