// Copyright (c) 2026 The Poisson_mesh_editing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PME_INTERNAL_MERGING_MERGE_STEPS_H
#define PME_INTERNAL_MERGING_MERGE_STEPS_H

// The results of merging's steps, each made by one step and read by the
// later ones (index arrays, no mesh type; Merge_core.h runs the steps):
//   cut_b()       Cut             (projection, cylindrical mapping) B cut where A's border landed
//   correspond()  Correspondence  both loops and their seam parameters
//   build_seam()  Seam            the seam's vertices, by parameter
//   stitch()      Stitching       the merged faces, each with its part and rest corners
//   refine()      Stitching       the same, refined and flipped for shape at the seam
// then the frames (Seam_fields) and the solve (Merge_core).

#include <Poisson_mesh_editing/exceptions.h>
#include <Poisson_mesh_editing/internal/merging/seam_tools.h>
#include <Poisson_mesh_editing/topology.h>
#include <Poisson_mesh_editing/types.h>

#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

namespace Poisson_mesh_editing {
namespace internal {

struct Seam_vertex
{
  int pos[2] = {-1, -1};      // position in loop A / aligned loop B, -1 if inserted
  double t = 0.0;             // seam parameter
  Eigen::Vector3d rest[2] = {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()}; // on boundary A / B
  Eigen::Vector3d on_b = Eigen::Vector3d::Zero();     // where weight 1 puts it: rest[1], or on the landing curve of a cut
};

// A vertex added inside a part's faces at the seam (the centre of a seam
// polygon, or a refinement's edge midpoint), the part it belongs to, and the
// vertices whose rotations it takes the mean of.
struct Centre
{
  int vertex;
  int side;
  std::vector<int> corners;
};

// B cut along the curve where A's border landed (cut_b).
struct Cut
{
  Merge_part b;                          // B's side that is kept, its border on the curve
  std::vector<std::pair<int, int>> keys; // (vertex of A, vertex of the cut B): the landings
  std::vector<int> b_cut_index;          // the cut B's index of every vertex of B (-1: cut away)
  Point_matrix landing;                  // where each border vertex of A landed (rows of A; empty after an exact cut)
  std::size_t cut_faces = 0;             // faces of B cut away
  bool exact = false;                    // B's faces split along the curve
  std::size_t snapped = 0;               // exact cut: crossings merged into B's vertices
};

// Both loops with their seam parameters in [0, 1), from the first key at 0
// (correspond). B's loop runs against its own border: B's faces must be
// reversed when `reverse_b`.
struct Correspondence
{
  std::vector<int> LA, LB;
  std::vector<double> tA, tB, key_param; // of the loops' vertices; of the keys
  bool reverse_b = false;
};

// The seam: both loops' vertices by parameter, near pairs made one (build_seam).
struct Seam
{
  std::vector<Seam_vertex> vertices;
  std::size_t snapped_pairs = 0;
  double max_gap = 0.0; // largest distance between the two rest positions of a seam vertex
};

// The merged connectivity (stitch, then refine): merged vertices 0 .. S-1
// are the seam's, then A's and B's others and the vertices added.
struct Stitching
{
  std::vector<Seam_vertex> seam;             // the seam it was built on
  std::vector<int> map[2];                   // merged vertex of every vertex of A / B
  std::vector<Triangle> faces;
  std::vector<int> face_part;                // 0: from A, 1: from B
  std::vector<Eigen::Matrix3d> corners;      // each face's rest corners in its own part
  std::vector<Centre> centres;
  std::vector<Eigen::Vector3d> rest;         // rest position of every merged vertex (seam vertices: on A)
  std::size_t centre_vertices = 0, pockets_removed = 0, refined_vertices = 0, seam_flips = 0;
  std::size_t vertices = 0;                  // merged vertices on a face (after refinement)

  std::size_t n() const { return rest.size(); }
  std::size_t S() const { return seam.size(); }
  // Merged vertex v's rest position in part `side` (seam vertices have one per part).
  Eigen::Vector3d rest_in(int side, int v) const
  {
    return std::size_t(v) < seam.size() ? seam[std::size_t(v)].rest[side] : rest[std::size_t(v)];
  }
};

// A length (or any measure of about the parts' size, which the merge makes
// 1) rounded to 2^-40: a sort by it, then by index, orders lengths equal in
// a part (a grid's edges) the same way at every scale, where the lengths
// themselves differ by the rounding of the scaled coordinates.
inline double tie_rounded(double l) { return std::round(std::ldexp(l, 40)); }

// Each part's rest surface normal at every seam vertex: the area-weighted
// normals of its stitched faces there (inserted seam points included).
template <class = void>
inline std::array<std::vector<Eigen::Vector3d>, 2> seam_surface_normals(const Stitching& mg)
{
  const std::size_t S = mg.S();
  std::array<std::vector<Eigen::Vector3d>, 2> normals;
  for(std::vector<Eigen::Vector3d>& n : normals) n.assign(S, Eigen::Vector3d::Zero());
  for(std::size_t f = 0; f < mg.faces.size(); ++f)
  {
    const Eigen::Matrix3d& C = mg.corners[f];
    const Eigen::Vector3d n = (C.row(1) - C.row(0)).cross(C.row(2) - C.row(0)).transpose();
    for(int c = 0; c < 3; ++c)
      if(std::size_t(mg.faces[f][c]) < S) normals[std::size_t(mg.face_part[f])][std::size_t(mg.faces[f][c])] += n;
  }
  return normals;
}

// Each of n vertices' distance in vertex rings over `faces` from the
// vertices 0 .. sources - 1 (0 on them), up to `rings`; -1 beyond.
template <class = void>
inline std::vector<int> ring_depths(std::size_t n, const std::vector<Triangle>& faces, std::size_t sources, int rings)
{
  // one sweep over the faces per ring (no adjacency built: the merge calls
  // this after each compute, on meshes much larger than the band)
  std::vector<int> depth(n, -1);
  for(std::size_t s = 0; s < sources && s < n; ++s) depth[s] = 0;
  for(int d = 1; d <= rings; ++d)
  {
    bool grew = false;
    for(const Triangle& t : faces)
      if(depth[std::size_t(t[0])] == d - 1 || depth[std::size_t(t[1])] == d - 1 || depth[std::size_t(t[2])] == d - 1)
        for(int v : t)
          if(depth[std::size_t(v)] < 0) { depth[std::size_t(v)] = d; grew = true; }
    if(!grew) break;
  }
  return depth;
}

// Removes the merged faces marked in `drop` (with their parts and corners).
template <class = void>
inline void remove_faces(Stitching& mg, const std::vector<char>& drop)
{
  std::size_t k = 0;
  while(k < mg.faces.size() && !drop[k]) ++k; // (the faces before the first that goes stay where they are)
  for(std::size_t f = k; f < mg.faces.size(); ++f)
    if(!drop[f])
    {
      mg.faces[k] = mg.faces[f];
      mg.face_part[k] = mg.face_part[f];
      mg.corners[k] = mg.corners[f];
      ++k;
    }
  mg.faces.resize(k);
  mg.face_part.resize(k);
  mg.corners.resize(k);
}

// The distance between segments pq and rs (a flip from diagonal pq to rs
// moves the surface by no more).
template <class = void>
inline double segment_distance(const Eigen::Vector3d& p, const Eigen::Vector3d& q, const Eigen::Vector3d& r,
                               const Eigen::Vector3d& s)
{
  const Eigen::Vector3d u = q - p, v = s - r, w = p - r;
  const double a = u.dot(u), b = u.dot(v), c = v.dot(v), d = u.dot(w), e = v.dot(w);
  const double den = a * c - b * b;
  double sc = den > 1e-300 ? std::clamp((b * e - c * d) / den, 0.0, 1.0) : 0.0;
  double tc = c > 0.0 ? std::clamp((b * sc + e) / c, 0.0, 1.0) : 0.0;
  sc = a > 0.0 ? std::clamp((b * tc - d) / a, 0.0, 1.0) : 0.0;
  return (w + sc * u - tc * v).norm();
}

// The border cycle of B through vertex v.
template <class = void>
inline std::vector<int> border_through(const internal::Merge_part& p, int v)
{
  for(const std::vector<int>& c : internal::border_cycles(internal::border_successors(p)))
    if(std::find(c.begin(), c.end(), v) != c.end()) return c;
  throw Invalid_input(p.name + ": vertex " + std::to_string(p.user(v)) + " is not on the cut's border");
}

// Smoothing passes of a loop of n vertices before its arc length is taken
// as the seam parameter: enough to average out zigzags of about
// sqrt(n) vertices (the jagged boundaries of the paper's Fig. 12).
template <class = void>
inline int loop_smoothing(std::size_t n) { return int(std::min<std::size_t>(n, 2000)); }

} // namespace internal
} // namespace Poisson_mesh_editing

#endif // PME_INTERNAL_MERGING_MERGE_STEPS_H
