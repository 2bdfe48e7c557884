// Copyright (c) 2026 The Poisson_mesh_editing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PME_INTERNAL_MERGING_MERGE_DATA_H
#define PME_INTERNAL_MERGING_MERGE_DATA_H

// What merging builds, step by step, on index arrays: the two parts and
// their boundary loops (reading), the seam parameters (correspondence.h),
// the seam and the stitched faces (stitching.h). Each step is a function
// of this record; the front end (Poisson_merger.h) runs them in order.

#include <Poisson_mesh_editing/internal/merging/seam_tools.h>
#include <Poisson_mesh_editing/merge_settings.h>
#include <Poisson_mesh_editing/topology.h>
#include <Poisson_mesh_editing/types.h>

#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <string>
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

struct Merge_data
{
  Merge_settings settings;
  Merge_part A, B;
  std::vector<int> LA, LB;                   // the boundary loops (B aligned with A after correspond())
  std::vector<double> tA, tB, key_param;     // seam parameters of the loops' vertices; of the keys
  std::vector<int> b_cut_index;              // after a cut: the new index of every input vertex of B (-1: cut away)
  Point_matrix landing;                      // Projection / mapping: where each border vertex of A landed on B
  std::vector<Seam_vertex> seam;
  std::vector<int> map[2];                   // merged vertex of every vertex of A / B
  std::vector<Triangle> faces;               // the merged faces (seam vertices first)
  std::vector<int> face_part;                // 0: from A, 1: from B
  std::vector<Eigen::Matrix3d> corners;      // each face's rest corners in its own part
  std::vector<Centre> centres;
  std::size_t n = 0;                         // merged vertices
  Point_matrix rest_guess;                   // rest positions of the merged vertices
  double weight = 0.5;
  Merge_report report;
};

// Each part's rest surface normal at every seam vertex: the area-weighted
// normals of its stitched faces there (inserted seam points included).
template <class = void>
inline std::array<std::vector<Eigen::Vector3d>, 2> seam_surface_normals(const Merge_data& mg)
{
  const std::size_t S = mg.seam.size();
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
  const std::vector<std::vector<int>> ring = vertex_rings(n, faces);
  std::vector<int> depth(n, -1), frontier;
  for(std::size_t s = 0; s < sources && s < n; ++s) { depth[s] = 0; frontier.push_back(int(s)); }
  for(int d = 1; d <= rings && !frontier.empty(); ++d)
  {
    std::vector<int> next;
    for(int v : frontier)
      for(int w : ring[std::size_t(v)])
        if(depth[std::size_t(w)] < 0) { depth[std::size_t(w)] = d; next.push_back(w); }
    frontier = std::move(next);
  }
  return depth;
}

// Removes the merged faces marked in `drop` (with their parts and corners).
template <class = void>
inline void remove_faces(Merge_data& mg, const std::vector<char>& drop)
{
  std::size_t k = 0;
  for(std::size_t f = 0; f < mg.faces.size(); ++f)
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

#endif // PME_INTERNAL_MERGING_MERGE_DATA_H
