#!/usr/bin/env bash
# Compile time of our headers beside CGAL's, in one run, on this machine:
#
# 1. Include cost of every public header: `g++ -fsyntax-only` of a file that
#    includes the kernel, Surface_mesh.h and the header, minus the same file
#    without the header (the bare file), beside the same figure for
#    CGAL/Surface_mesh_deformation.h; the ratio to CGAL's is printed per
#    header (the target for a capability header: at most 2.0).
# 2. Three algorithms in one translation unit: deformation, denoising and
#    interpolation of ours called once each on a Surface_mesh, beside
#    CGAL's Surface_mesh_deformation, smooth_shape and fair, both compiled
#    to an object with the release flags (-O2, -std=c++17) and our
#    warnings; seconds and peak memory of each and their ratio (target: at
#    most 1.0).
#
#   benchmark/compile_time.sh [--repeats N] [--headers "A.h B.h ..."] [--no-tu] [--no-headers]
#     --repeats N   runs of each compile, the fastest counts (default 3)
#     --headers     only these public headers (names under include/Poisson_mesh_editing)
set -euo pipefail
cd "$(dirname "$0")/.."
repeats=3
only=""
do_tu=1
do_headers=1
while [ $# -gt 0 ]; do
  case "$1" in
    --repeats) repeats=$2; shift 2 ;;
    --headers) only=$2; shift 2 ;;
    --no-tu) do_tu=0; shift ;;
    --no-headers) do_headers=0; shift ;;
    *) echo "compile_time.sh: unknown option $1 (see the comment at the top of the script)" >&2; exit 2 ;;
  esac
done
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cxx=${CXX:-g++}
base_flags=(-std=c++17 -O2 -DNDEBUG -DCGAL_EIGEN3_ENABLED -Iinclude -I/usr/include/eigen3 -Wall -Wextra -Wpedantic
            -Wno-maybe-uninitialized)

# Seconds and peak MB of the fastest of $repeats runs of a compile ("fail 0"
# if it does not compile). Extra flags after MODE (a package's include path).
measure() { # measure FILE MODE [FLAGS...] (MODE: -c or -fsyntax-only)
  local file=$1 mode=$2
  shift 2
  local best="" mem=""
  for _ in $(seq "$repeats"); do
    /usr/bin/time -o "$work/time" -f "%e %M %x" "$cxx" "${base_flags[@]}" "$@" "$mode" "$file" -o "$work/x.o" \
      >/dev/null 2>&1 || true
    local s m x
    read -r s m x < <(tail -1 "$work/time")
    if [ "${x:-1}" != 0 ]; then echo "fail 0"; return; fi
    if [ -z "$best" ] || awk "BEGIN{exit !($s < $best)}"; then best=$s; mem=$m; fi
  done
  echo "$best $((mem / 1024))"
}

include_file() { # include_file OUT HEADER...
  local out=$1 h
  shift
  {
    echo '#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>'
    echo '#include <CGAL/Surface_mesh.h>'
    for h in "$@"; do echo "#include <$h>"; done
    echo 'int main() { return 0; }'
  } >"$out"
}

if [ "$do_headers" = 1 ]; then
  include_file "$work/bare.cpp"
  include_file "$work/cgal_h.cpp" CGAL/Surface_mesh_deformation.h
  read -r bare _ < <(measure "$work/bare.cpp" -fsyntax-only)
  read -r cgal_h _ < <(measure "$work/cgal_h.cpp" -fsyntax-only)
  cgal_cost=$(awk -v a="$cgal_h" -v b="$bare" 'BEGIN{printf "%.2f", a - b}')
  printf 'include cost = g++ -fsyntax-only of kernel + Surface_mesh.h + the header, minus the bare file (%s s); best of %s\n' \
    "$bare" "$repeats"
  printf '%-48s %8s %8s\n' header "cost (s)" "x CGAL"
  printf '%-48s %8s %8s\n' CGAL/Surface_mesh_deformation.h "$cgal_cost" 1.00
  if [ -n "$only" ]; then
    headers=$only
  else
    headers=$(cd include/Poisson_mesh_editing && find . -name '*.h' -not -path './internal/*' | sed 's|^\./||' | sort)
  fi
  for h in $headers; do
    include_file "$work/h.cpp" "Poisson_mesh_editing/$h"
    extra=()
    # The PETSc header needs the include paths of PETSc and MPI; CHOLMOD's
    # header needs SuiteSparse's (Debian's path, as CMake finds it).
    [ "$h" = Petsc_solver_traits.h ] && read -r -a extra < <(pkg-config --cflags PETSc mpi 2>/dev/null || true)
    [ "$h" = Cholmod_supernodal_traits.h ] && extra=(-I/usr/include/suitesparse)
    read -r t _ < <(measure "$work/h.cpp" -fsyntax-only "${extra[@]}")
    if [ "$t" = fail ]; then
      printf '%-48s %8s %8s\n' "$h" "n/a" "(does not compile here: a package missing?)"
      continue
    fi
    awk -v h="$h" -v t="$t" -v b="$bare" -v c="$cgal_cost" \
      'BEGIN{d = t - b; if (d < 0) d = 0; printf "%-48s %8.2f %8.2f\n", h, d, (c > 0 ? d / c : 0)}'
  done
fi

if [ "$do_tu" = 1 ]; then
  cat > "$work/ours.cpp" <<'CPP'
#include <Poisson_mesh_editing/Poisson_deformation.h>
#include <Poisson_mesh_editing/Poisson_shape_interpolator.h>
#include <Poisson_mesh_editing/Normal_driven_filter.h>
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
  read -r ours_s ours_m < <(measure "$work/ours.cpp" -c)
  read -r cgal_s cgal_m < <(measure "$work/cgal.cpp" -c)
  printf 'three algorithms, ours (deformation + denoising + interpolation): %s s, %s MB\n' "$ours_s" "$ours_m"
  printf 'three algorithms, CGAL (Surface_mesh_deformation + smooth_shape + fair): %s s, %s MB\n' "$cgal_s" "$cgal_m"
  awk -v a="$ours_s" -v b="$cgal_s" 'BEGIN{printf "ratio ours / CGAL: %.2f (target at most 1.00)\n", a / b}'
fi
