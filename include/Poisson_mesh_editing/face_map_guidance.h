// Copyright (c) 2026 The Poisson_mesh_editing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PME_FACE_MAP_GUIDANCE_H
#define PME_FACE_MAP_GUIDANCE_H

/// \file face_map_guidance.h
/// Guidance from per-face linear maps: divergence right-hand sides of the Poisson equation.

// Step 2 of the engine: per-face 3x3 maps in, divergence right-hand sides
// out. The source triangles (possibly another mesh with the domain's
// connectivity) are transformed by their face's map, and the gradient of
// each coordinate of the transformed triangle is taken on the domain face.

#include <Poisson_mesh_editing/Discrete_operators.h>
#include <Poisson_mesh_editing/exceptions.h>
#include <Poisson_mesh_editing/internal/base/memory.h>
#include <Poisson_mesh_editing/internal/base/parallel.h>

#include <Eigen/Core>

#include <algorithm>
#include <string>
#include <vector>

namespace Poisson_mesh_editing {
namespace internal {

template <class = void>
inline void check_guidance_source(const Discrete_operators& ops, const Point_matrix& source)
{
  if(std::size_t(source.rows()) != ops.number_of_vertices())
    throw Invalid_input("guidance: the source has " + std::to_string(source.rows()) + " vertices, the domain " +
                        std::to_string(ops.number_of_vertices()));
}

} // namespace internal

/// \ingroup PkgPoissonMeshEditingEngine
/// The guidance field of face `f` as a 3x3 matrix `W` whose column `d` is
/// the gradient, on the domain face, of coordinate `d` of the source face
/// mapped by `M`: `W = (sum_c g_c p_c^T) M^T`.
template <class = void>
inline Eigen::Matrix3d mapped_face_gradient(const Discrete_operators& ops, const Point_matrix& source,
                                            std::size_t f, const Eigen::Matrix3d& M)
{
  const Triangle& t = ops.faces()[f];
  Eigen::Matrix3d P; // rows: source corners
  for(int c = 0; c < 3; ++c) P.row(c) = source.row(t[c]);
  return ops.hat_gradients(f) * P * M.transpose();
}

/// \ingroup PkgPoissonMeshEditingEngine
/// `add_guidance_divergence()` for many maps over one domain and source:
/// the constant part of each face's contribution, `A_f G_f^T G_f P_f`
/// (`G_f` its hat gradients, `P_f` its source corners), is computed once,
/// so each new set of maps costs one 3x3 product per face. Use it when the
/// same source is guided again and again (frames, edits, iterations).
class Face_map_guidance
{
public:
  /// Precomputes the faces' constant parts. Throws `Invalid_input` if
  /// `source` does not have one row per domain vertex.
  template <class = void>
  Face_map_guidance(const Discrete_operators& ops, const Point_matrix& source) : ops_(&ops)
  {
    internal::check_guidance_source(ops, source);
    precompute([&](std::size_t f, int c) -> Eigen::RowVector3d { return source.row(ops.faces()[f][c]); });
  }

  /// The guidance of the domain itself: the source is the domain's own
  /// positions. Nothing is stored per face: the constant part of face `f`
  /// is then `A_f G_f^T` (`G_f P_f`, the gradient of the face's own
  /// positions, is its tangent projector, and the rows of `G_f^T` are
  /// tangent), so each map costs one 3x3 product from the operators alone.
  /// Equal, to rounding, to `Face_map_guidance(ops, points)` with the
  /// points the operators were built from.
  explicit Face_map_guidance(const Discrete_operators& ops) : ops_(&ops) {}

  /// The same with a source given face by face: row `c` of
  /// `face_corners[f]` is corner `c` of face `f` (see the per-face
  /// constructor of `Discrete_operators`). Throws `Invalid_input` on a size
  /// mismatch.
  template <class = void>
  Face_map_guidance(const Discrete_operators& ops, const std::vector<Eigen::Matrix3d>& face_corners) : ops_(&ops)
  {
    if(face_corners.size() != ops.number_of_faces())
      throw Invalid_input("guidance: the source has " + std::to_string(face_corners.size()) +
                          " faces, the domain " + std::to_string(ops.number_of_faces()));
    precompute([&](std::size_t f, int c) -> Eigen::RowVector3d { return face_corners[f].row(c); });
  }

  /// Scratch space of `add_divergence()`; a caller that adds many times
  /// (an iteration) keeps one and saves two allocations per call.
  struct Workspace
  {
    std::vector<Eigen::Matrix3d> contributions;                      ///< one per face of a block
    Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor> sums;  ///< one row per vertex
  };

  /// Adds the divergence of the guidance of the maps `map_of_face(f)` into
  /// columns `first_column .. first_column + 2` of `rhs` (`n x k`); as
  /// `add_guidance_divergence()`, for this object's domain and source.
  template <class FaceMapFunction>
  void add_divergence(const FaceMapFunction& map_of_face, Eigen::MatrixXd& rhs, Eigen::Index first_column = 0) const
  {
    // The scratch space is the call's own, so one object can serve several
    // threads at once.
    Workspace scratch;
    add_divergence(map_of_face, rhs, first_column, scratch);
  }

  /// The same with the caller's scratch space; with `faces` (increasing
  /// face indices), of those faces only (an iteration that knows which
  /// faces can change).
  template <class FaceMapFunction>
  void add_divergence(const FaceMapFunction& map_of_face, Eigen::MatrixXd& rhs, Eigen::Index first_column,
                      Workspace& scratch, const std::vector<int>* faces = nullptr) const
  {
    const Discrete_operators& ops = *ops_;
    if(K_.empty()) // the domain is its own source (or there is no face)
      add_face_contributions(ops, [&](std::size_t f) -> Eigen::Matrix3d {
        return (ops.area(f) * ops.hat_gradients(f).transpose()) * map_of_face(f).transpose();
      }, rhs, first_column, scratch, faces);
    else
      add_face_contributions(ops, [&](std::size_t f) -> Eigen::Matrix3d { return K_[f] * map_of_face(f).transpose(); },
                             rhs, first_column, scratch, faces);
  }

  /// Adds `contribution(f)` (a 3x3 matrix; row `c` belongs to corner `c`)
  /// of every face of positive area to the rows of its corners in columns
  /// `first_column .. first_column + 2` of `rhs`: the scatter every guidance
  /// goes through. On large meshes the contributions are computed in
  /// parallel, a block of faces at a time (the scratch space holds one
  /// block, not one per face), and summed in face order, so the result does
  /// not depend on the number of threads. With `faces` (increasing face
  /// indices), those faces only. Throws `Invalid_input` if `rhs` has the
  /// wrong size.
  template <class ContributionFunction>
  static void add_face_contributions(const Discrete_operators& ops, const ContributionFunction& contribution,
                                     Eigen::MatrixXd& rhs, Eigen::Index first_column, Workspace& scratch,
                                     const std::vector<int>* faces = nullptr)
  {
    if(std::size_t(rhs.rows()) != ops.number_of_vertices() || first_column < 0 || first_column + 3 > rhs.cols())
      throw Invalid_input("guidance: the right-hand side matrix has the wrong size");
    // Accumulate row-major (one cache line per corner), then add once.
    auto& buffer = scratch.sums;
    internal::resize_large(buffer, rhs.rows(), 3);
    buffer.setZero();
    const std::size_t nf = faces ? faces->size() : ops.number_of_faces();
    auto face = [&](std::size_t i) { return faces ? std::size_t((*faces)[i]) : i; };
    auto add = [&](std::size_t f, const Eigen::Matrix3d& m) {
      const Triangle& t = ops.faces()[f];
      for(int c = 0; c < 3; ++c) buffer.row(t[c]) += m.row(c);
    };
    if(nf >= parallel_threshold)
    {
      // The maps (the costly part: a rotation per face) in parallel, the
      // scatter serially, block by block: a block's contributions stay in
      // cache, and the scratch space is a few megabytes at any size.
      constexpr std::size_t block = std::size_t(1) << 16;
      std::vector<Eigen::Matrix3d>& contributions = scratch.contributions;
      internal::resize_large(contributions, std::min(nf, block));
      for(std::size_t first = 0; first < nf; first += block)
      {
        const std::size_t count = std::min(block, nf - first);
        internal::for_each_index(count, [&](std::size_t i) {
          const std::size_t f = face(first + i);
          contributions[i] = ops.area(f) == 0.0 ? Eigen::Matrix3d::Zero().eval() : Eigen::Matrix3d(contribution(f));
        });
        for(std::size_t i = 0; i < count; ++i) add(face(first + i), contributions[i]);
      }
    }
    else
      for(std::size_t i = 0; i < nf; ++i)
      {
        const std::size_t f = face(i);
        if(ops.area(f) != 0.0) add(f, contribution(f));
      }
    rhs.middleCols<3>(first_column) += buffer;
  }

  /// The constant part of face `f`'s contribution, `A_f G_f^T G_f P_f`,
  /// for the source corners `P` (rows).
  template <class = void>
  static Eigen::Matrix3d constant_part(const Discrete_operators& ops, std::size_t f, const Eigen::Matrix3d& P)
  {
    const Eigen::Matrix3d& G = ops.hat_gradients(f);
    return ops.area(f) * G.transpose() * G * P;
  }

  /// With TBB (macro `PME_HAS_TBB`), meshes with at least this many faces
  /// evaluate their maps in parallel; `map_of_face` must then be safe to
  /// call concurrently (a pure function of the face).
  static constexpr std::size_t parallel_threshold = internal::parallel_threshold;

private:
  template <class CornerFunction>
  void precompute(const CornerFunction& corner)
  {
    internal::resize_large(K_, ops_->number_of_faces());
    internal::for_each_index(K_.size(), [&](std::size_t f) {
      Eigen::Matrix3d P; // rows: source corners
      for(int c = 0; c < 3; ++c) P.row(c) = corner(f, c);
      K_[f] = constant_part(*ops_, f, P);
    });
  }

  const Discrete_operators* ops_;
  std::vector<Eigen::Matrix3d> K_; // one per face; empty for the domain as its own source
};

/// \ingroup PkgPoissonMeshEditingEngine
/// Adds the divergence of the guidance field given by per-face maps into
/// columns `first_column .. first_column + 2` of `rhs` (`n x k`).
/// `map_of_face(f)` returns the 3x3 map of face `f` (by face index); it is
/// called once per non-degenerate face. `source` has one row per domain
/// vertex. Throws `Invalid_input` on a size mismatch. For repeated calls
/// with the same source, keep a `Face_map_guidance`.
template <class FaceMapFunction>
void add_guidance_divergence(const Discrete_operators& ops, const Point_matrix& source,
                             const FaceMapFunction& map_of_face, Eigen::MatrixXd& rhs,
                             Eigen::Index first_column = 0)
{
  Face_map_guidance::Workspace scratch;
  add_guidance_divergence(ops, source, map_of_face, rhs, first_column, scratch);
}

/// \ingroup PkgPoissonMeshEditingEngine
/// The same with the caller's scratch space (an iteration keeps one and
/// saves its allocations on every call). The constant parts are computed
/// face by face as the maps are applied, not stored.
template <class FaceMapFunction>
void add_guidance_divergence(const Discrete_operators& ops, const Point_matrix& source,
                             const FaceMapFunction& map_of_face, Eigen::MatrixXd& rhs, Eigen::Index first_column,
                             Face_map_guidance::Workspace& scratch)
{
  internal::check_guidance_source(ops, source);
  Face_map_guidance::add_face_contributions(ops, [&](std::size_t f) -> Eigen::Matrix3d {
    const Triangle& t = ops.faces()[f];
    Eigen::Matrix3d P; // rows: source corners
    for(int c = 0; c < 3; ++c) P.row(c) = source.row(t[c]);
    return Face_map_guidance::constant_part(ops, f, P) * map_of_face(f).transpose();
  }, rhs, first_column, scratch);
}

/// \ingroup PkgPoissonMeshEditingEngine
/// The divergence right-hand side (`n x 3`) of the guidance field of the
/// per-face maps `maps` (one per face, by face index) applied to `source`.
/// With every map the identity and `source` the domain, solving returns the
/// domain; with one rotation `R` for all faces, the domain rotated by `R`.
template <class = void>
inline Eigen::MatrixXd guidance_divergence(const Discrete_operators& ops, const Point_matrix& source,
                                           const std::vector<Eigen::Matrix3d>& maps)
{
  if(maps.size() != ops.number_of_faces())
    throw Invalid_input("guidance: " + std::to_string(maps.size()) + " face maps for " +
                        std::to_string(ops.number_of_faces()) + " faces");
  Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(Eigen::Index(ops.number_of_vertices()), 3);
  add_guidance_divergence(ops, source, [&](std::size_t f) -> const Eigen::Matrix3d& { return maps[f]; },
                          rhs, 0);
  return rhs;
}

} // namespace Poisson_mesh_editing

#endif // PME_FACE_MAP_GUIDANCE_H
