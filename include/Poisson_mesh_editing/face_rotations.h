// Copyright (c) 2026 The Poisson_mesh_editing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PME_FACE_ROTATIONS_H
#define PME_FACE_ROTATIONS_H

/// \file face_rotations.h
/// Per-face rotations and stretches between two compatible shapes, on consistent angle branches.

// Per-face rotations and stretches between two shapes with the same
// triangles, with rotation angles on consistent branches across the mesh:
// the rotation tools applied to a whole mesh.

#include <Poisson_mesh_editing/Indexed_mesh.h>
#include <Poisson_mesh_editing/rotation_tools.h>
#include <Poisson_mesh_editing/topology.h>

#include <Eigen/Core>

#include <algorithm>
#include <cstdint>
#include <queue>
#include <tuple>
#include <utility>
#include <vector>

namespace Poisson_mesh_editing {

/// \ingroup PkgPoissonMeshEditingRotations
/// Per-face polar factors of the maps taking one shape's faces onto
/// another's: `H_f = R_f S_f`, with `R_f` stored as a rotation vector.
struct Face_polar_factors
{
  std::vector<Eigen::Vector3d> rotation; ///< rotation vectors, on consistent branches
  std::vector<Eigen::Matrix3d> stretch;  ///< symmetric factors
  std::vector<int> degenerate_source;    ///< faces given the identity: no frame in the source
  std::vector<int> collapsed_or_flipped; ///< faces with det H <= 0 (a zero-area or reflected target face)
  std::size_t beyond_half_turn = 0;      ///< faces whose chosen angle exceeds pi
  double max_angle = 0.0;                ///< largest chosen angle, radians
};

/// \ingroup PkgPoissonMeshEditingRotations
/// Moves every rotation vector to the branch (angle + 2 pi k about its
/// axis) closest to that of a neighbour, so that a rotation field that
/// turns smoothly past 180 degrees (a bar twisted by 270 degrees) keeps
/// growing instead of jumping to the short way round.
///
/// The decisions follow a minimum spanning tree of the dual graph, whose
/// edge weights are the angles between neighbouring faces' rotations
/// (Prim's algorithm, from the face of smallest angle in each connected
/// component): each face takes its branch from the neighbour whose rotation
/// is closest to its own, so rough regions (thin features, slivers), where
/// neighbouring rotations differ a lot and the branch is ambiguous, are
/// crossed last and cannot propagate a wrong choice into smooth regions.
/// `adjacency` is `face_adjacency()`'s lists, or any container whose
/// element `f` is a range of face `f`'s neighbours.
template <class FaceAdjacency>
void make_rotation_branches_consistent(std::vector<Eigen::Vector3d>& rotation, const FaceAdjacency& adjacency)
{
  const std::size_t nf = rotation.size();
  std::vector<Eigen::Quaterniond> q(nf);
  for(std::size_t f = 0; f < nf; ++f)
  {
    const double a = rotation[f].norm();
    q[f] = a > 0.0 ? Eigen::Quaterniond(Eigen::AngleAxisd(a, rotation[f] / a)) : Eigen::Quaterniond::Identity();
  }
  std::vector<int> order(nf);
  for(std::size_t f = 0; f < nf; ++f) order[f] = int(f);
  // Seeds in order of increasing angle, ties by index: deterministic.
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return rotation[std::size_t(a)].norm() < rotation[std::size_t(b)].norm(); });
  std::vector<char> done(nf, 0);
  using Item = std::tuple<double, int, int>; // (angle between rotations, face, parent)
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> heap;
  for(int seed : order)
  {
    if(done[std::size_t(seed)]) continue;
    heap.emplace(0.0, seed, -1);
    while(!heap.empty())
    {
      const auto [w, f, parent] = heap.top();
      heap.pop();
      if(done[std::size_t(f)]) continue;
      done[std::size_t(f)] = 1;
      if(parent >= 0)
        rotation[std::size_t(f)] =
          closest_equivalent_rotation_vector(rotation[std::size_t(f)], rotation[std::size_t(parent)]);
      for(int g : adjacency[std::size_t(f)])
        if(!done[std::size_t(g)])
          heap.emplace(q[std::size_t(f)].angularDistance(q[std::size_t(g)]), g, f);
    }
  }
}

/// \ingroup PkgPoissonMeshEditingRotations
/// Polar factors of the per-face deformation gradients from `from` to `to`
/// (same triangles), with rotation branches made consistent over
/// `adjacency`. A degenerate source face gets the identity and is listed.
template <class FaceAdjacency>
Face_polar_factors face_polar_factors(const Point_matrix& from, const Point_matrix& to,
                                      const std::vector<Triangle>& faces, const FaceAdjacency& adjacency)
{
  Face_polar_factors out;
  out.rotation.assign(faces.size(), Eigen::Vector3d::Zero());
  out.stretch.assign(faces.size(), Eigen::Matrix3d::Identity());
  for(std::size_t f = 0; f < faces.size(); ++f)
  {
    const Triangle& t = faces[f];
    Eigen::Matrix3d H;
    if(!deformation_gradient(from.row(t[0]).transpose(), from.row(t[1]).transpose(), from.row(t[2]).transpose(),
                             to.row(t[0]).transpose(), to.row(t[1]).transpose(), to.row(t[2]).transpose(), H))
    {
      out.degenerate_source.push_back(int(f));
      continue;
    }
    const Polar_decomposition pd = polar_decomposition(H);
    if(pd.reflection || !(H.determinant() > 1e-14 * std::max(1.0, H.squaredNorm() * std::sqrt(H.squaredNorm()))))
      out.collapsed_or_flipped.push_back(int(f));
    out.rotation[f] = rotation_vector(pd.R);
    out.stretch[f] = pd.S;
  }
  make_rotation_branches_consistent(out.rotation, adjacency);
  for(const Eigen::Vector3d& r : out.rotation)
  {
    const double a = r.norm();
    out.max_angle = std::max(out.max_angle, a);
    if(a > M_PI + 1e-9) ++out.beyond_half_turn;
  }
  return out;
}

} // namespace Poisson_mesh_editing

#endif // PME_FACE_ROTATIONS_H
