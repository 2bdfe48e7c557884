// Copyright (c) 2026 The Poisson_mesh_editing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PME_INTERNAL_MERGING_SEAM_FIELDS_H
#define PME_INTERNAL_MERGING_SEAM_FIELDS_H

// Merging, step 3 (how merging chooses its per-face maps): the frames of
// each part's seam turn to those of the placed seam; each part carries the
// change inward as one editable closed-curve condition (the conditions and
// their propagation, no solver), blended with the identity by its strength; a face's map averages
// its corners' rotations (quaternion moment) times their mean log-scale.

#include <Poisson_mesh_editing/deformation_settings.h>
#include <Poisson_mesh_editing/internal/deformation/Condition_propagation.h>
#include <Poisson_mesh_editing/internal/merging/merge_steps.h>
#include <Poisson_mesh_editing/merge_settings.h>
#include <Poisson_mesh_editing/internal/base/parallel.h>
#include <Poisson_mesh_editing/rotation_tools.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <vector>

namespace Poisson_mesh_editing {
namespace internal {

// `SolverTraits`: the heat method's factorization (the merge's solver).
template <class SolverTraits>
class Seam_fields
{
public:
  // Each part with its loop (of the correspondence) as one editable closed
  // curve: its propagation carries the seam's frame changes inward. The
  // seam's frames are those of the stitching `st`.
  void build(const Merge_part& A, const Merge_part& B, const Correspondence& c, const Stitching& st,
             const Merge_settings& settings, const SolverTraits& traits)
  {
    naive_ = settings.mode == Editing_mode::Naive;
    if(naive_) return;
    surface_frames_ = settings.surface_frames;
    window_ = std::size_t(std::max(1, int(std::lround(settings.tangent_window * double(st.S())))));
    const Merge_part* parts[2] = {&A, &B};
    loops_[0] = c.LA;
    loops_[1] = c.LB;
    for(int side = 0; side < 2; ++side)
    {
      Part_field& pf = field_[side];
      const Merge_part& p = *parts[side];
      Deformation_settings ds;
      ds.distances = settings.distances;
      // The seam's changes vary little between neighbouring samples: the
      // eigenvector average (the face maps' too) serves, at less cost.
      ds.averaging = Quaternion_averaging::Order_independent;
      pf.propagation = std::make_unique<Condition_propagation<SolverTraits>>(p.X, p.F, ds, traits);
      pf.condition = pf.propagation->add(Condition_kind::Editable, loops_[side], Condition_shape::Closed_curve,
                                         settings.propagation);
      const Condition_data& d = pf.propagation->condition(pf.condition);
      for(std::size_t k = 0; k < d.vertices.size(); ++k) pf.frames.push_back(d.R[k] * d.F0[k]);
    }
    // the borders' frames and leans depend on the rest shapes only
    const std::array<std::vector<Eigen::Vector3d>, 2> normals = seam_surface_normals(st);
    for(int side = 0; side < 2; ++side)
    {
      border_frames_[side] = curve_frames(st, side, Eigen::MatrixXd());
      lean_[side] = leans(border_frames_[side], normals[std::size_t(side)]);
    }
  }

  // Rotation and scale of each seam vertex, from the frames of side `side`'s
  // seam to those of the placed seam x (rows 0 .. S-1). A frame is the
  // curve's tangent (a chord over the window), its mean-plane normal made
  // orthogonal to it, and their cross product; with `surface_frames`, the
  // placed seam's frame is also turned about its tangent: the placed seam
  // leans (1 - w) times A's lean plus w times B's (leans()), and the side
  // turns by the difference from its own lean.
  void seam_changes(const Stitching& st, double weight, int side, const Eigen::MatrixXd& x,
                    std::vector<Eigen::Quaterniond>& q, std::vector<double>& s) const
  {
    const std::size_t S = st.S();
    const Curve_frames& own = border_frames_[side];
    const Curve_frames seam = curve_frames(st, 2, x);
    q.assign(S, Eigen::Quaterniond::Identity());
    s.assign(S, 1.0);
    for(std::size_t i = 0; i < S; ++i)
    {
      const double c0 = own.chord[i], c1 = seam.chord[i];
      if(!(c0 > 0.0) || !(c1 > 0.0)) continue;
      Eigen::Matrix3d F1 = seam.F[i];
      if(surface_frames_)
      {
        const double twist = (1.0 - weight) * lean_[0][i] + weight * lean_[1][i] - lean_[side][i];
        F1 = Eigen::AngleAxisd(twist, F1.col(1)).toRotationMatrix() * F1;
      }
      q[i] = Eigen::Quaterniond(F1 * own.F[i].transpose()).normalized();
      s[i] = c1 / c0;
    }
  }

  // Per-face maps s R of the propagated changes (identity in naive mode)
  // for the faces of `mg` (the stitching built on, or one with other faces
  // on the same vertices), the seam placed at x (rows 0 .. S-1) by `weight`.
  std::vector<Eigen::Matrix3d> face_maps(const Stitching& mg, double weight, const Eigen::MatrixXd& x)
  {
    std::vector<Eigen::Matrix3d> maps(mg.faces.size(), Eigen::Matrix3d::Identity());
    if(naive_) return maps;
    const std::size_t S = mg.S();
    // per side, the rotation and scale of every merged vertex of that side
    std::vector<Eigen::Quaterniond> vq[2];
    std::vector<double> vs[2];
    for(int side = 0; side < 2; ++side)
    {
      std::vector<Eigen::Quaterniond> sq;
      std::vector<double> ss;
      seam_changes(mg, weight, side, x, sq, ss);
      vq[side].assign(mg.n(), Eigen::Quaterniond::Identity());
      vs[side].assign(mg.n(), 1.0);
      for(std::size_t i = 0; i < S; ++i) { vq[side][i] = sq[i]; vs[side][i] = ss[i]; }
      const Part_field& pf = field_[side];
      const std::vector<int>& L = loops_[side];
      for(std::size_t k = 0; k < L.size(); ++k)
      {
        const std::size_t seam = std::size_t(mg.map[side][std::size_t(L[k])]);
        pf.propagation->conditions().set_frame(pf.condition, std::size_t(L[k]), sq[seam].toRotationMatrix() * pf.frames[k],
                                               ss[seam]);
      }
      pf.propagation->propagate_changes();
      const std::vector<Eigen::Quaterniond>& pq = pf.propagation->vertex_rotations();
      const std::vector<double>& ps = pf.propagation->vertex_scales();
      const std::vector<double>& strength = pf.propagation->condition(pf.condition).strength;
      for(std::size_t v = 0; v < mg.map[side].size(); ++v)
      {
        const std::size_t m = std::size_t(mg.map[side][v]);
        if(m < S) continue;
        const double r = std::clamp(strength[v], 0.0, 1.0);
        vq[side][m] = slerp(Eigen::Quaterniond::Identity(), pq[v], r);
        vs[side][m] = std::pow(ps[v], r);
      }
    }
    for(const Centre& c : mg.centres)
    {
      Eigen::Matrix4d M = Eigen::Matrix4d::Zero();
      double l = 0.0;
      for(int m : c.corners)
      {
        const Eigen::Quaterniond& qq = vq[c.side][std::size_t(m)];
        M += qq.coeffs() * qq.coeffs().transpose();
        l += std::log(vs[c.side][std::size_t(m)]) / double(c.corners.size());
      }
      vq[c.side][std::size_t(c.vertex)] = quaternion_average_from_moment(M, vq[c.side][std::size_t(c.corners[0])]);
      vs[c.side][std::size_t(c.vertex)] = std::exp(l);
    }
    for_each_index(mg.faces.size(), [&](std::size_t f) {
      const int side = mg.face_part[f];
      const Triangle& t = mg.faces[f];
      Eigen::Matrix4d M = Eigen::Matrix4d::Zero();
      double l = 0.0;
      for(int c = 0; c < 3; ++c)
      {
        const Eigen::Quaterniond& qq = vq[side][std::size_t(t[c])];
        M += qq.coeffs() * qq.coeffs().transpose();
        l += std::log(vs[side][std::size_t(t[c])]) / 3.0;
      }
      maps[f] = std::exp(l) * quaternion_average_from_moment(M, vq[side][std::size_t(t[0])]).toRotationMatrix();
    });
    return maps;
  }

private:
  // The frames of one curve (0: border A, 1: border B, 2: the placed seam x,
  // unused for the borders) at the seam vertices, and the chord lengths (0
  // where degenerate).
  struct Curve_frames
  {
    std::vector<Eigen::Matrix3d> F;
    std::vector<double> chord;
  };

  Curve_frames curve_frames(const Stitching& mg, int which, const Eigen::MatrixXd& x) const
  {
    const std::size_t S = mg.S();
    const std::size_t k = window_ % S;
    auto curve = [&](std::size_t i) -> Eigen::Vector3d {
      return which == 2 ? Eigen::Vector3d(x.row(Eigen::Index(i)).transpose()) : mg.seam[i].rest[which];
    };
    Eigen::Vector3d c = Eigen::Vector3d::Zero(), n = Eigen::Vector3d::Zero();
    for(std::size_t i = 0; i < S; ++i) c += curve(i);
    c /= double(S);
    for(std::size_t i = 0; i < S; ++i) n += (curve(i) - c).cross(curve((i + 1) % S) - c);
    const Eigen::Vector3d nrm = n.norm() > 0.0 ? Eigen::Vector3d(n.normalized()) : Eigen::Vector3d::UnitZ();
    Curve_frames cf;
    cf.F.assign(S, Eigen::Matrix3d::Identity());
    cf.chord.assign(S, 0.0);
    for(std::size_t i = 0; i < S; ++i)
    {
      const Eigen::Vector3d d = curve((i + k) % S) - curve((i + S - k) % S);
      if(!(d.norm() > 0.0)) continue;
      const Eigen::Vector3d tg = d.normalized(), nn = nrm - nrm.dot(tg) * tg;
      if(!(nn.norm() > 1e-9)) continue;
      cf.chord[i] = d.norm();
      cf.F[i].col(0) = nn.normalized();
      cf.F[i].col(1) = tg;
      cf.F[i].col(2) = cf.F[i].col(0).cross(tg);
    }
    return cf;
  }

  // How far a part's surface leans about the seam tangent at each seam
  // vertex, against its mean lean along the whole seam (the angle from the
  // border frame's normal to the surface normal, both orthogonal to the
  // tangent, minus its circular mean; averaged over the tangent window). A
  // surface meeting the seam the same way all along (a tube's wall on a
  // plane) leans 0 everywhere; a saddle-shaped border leans back and forth.
  // Only how the angle between the two surfaces varies along the seam is
  // followed, never the angle itself.
  std::vector<double> leans(const Curve_frames& border, const std::vector<Eigen::Vector3d>& normals) const
  {
    const std::size_t S = normals.size(), k = window_;
    std::vector<double> phi(S, 0.0);
    std::vector<char> valid(S, 0);
    double sc = 0.0, ss = 0.0;
    for(std::size_t i = 0; i < S; ++i)
    {
      if(!(border.chord[i] > 0.0)) continue;
      const Eigen::Vector3d u = border.F[i].col(0), t = border.F[i].col(1), n = normals[i];
      const Eigen::Vector3d np = n - n.dot(t) * t;
      if(!(np.norm() > 0.1 * n.norm())) continue; // the surface normal nearly along the seam
      phi[i] = std::atan2(t.dot(u.cross(np)), u.dot(np));
      valid[i] = 1;
      sc += std::cos(phi[i]);
      ss += std::sin(phi[i]);
    }
    const double mean = std::atan2(ss, sc);
    std::vector<double> dev(S, 0.0), lean(S, 0.0);
    for(std::size_t i = 0; i < S; ++i)
      if(valid[i]) dev[i] = std::remainder(phi[i] - mean, 2.0 * M_PI);
    for(std::size_t i = 0; i < S; ++i)
    {
      double sum = 0.0;
      std::size_t count = 0;
      for(std::size_t j = 0; j <= 2 * k && j < S; ++j)
      {
        const std::size_t m = (i + S - k % S + j) % S;
        if(valid[m]) { sum += dev[m]; ++count; }
      }
      lean[i] = count ? sum / double(count) : 0.0;
    }
    return lean;
  }

  struct Part_field
  {
    std::unique_ptr<Condition_propagation<SolverTraits>> propagation;
    std::size_t condition = 0;
    std::vector<Eigen::Matrix3d> frames; // original frames of the loop vertices
  };
  bool naive_ = false, surface_frames_ = false;
  std::size_t window_ = 1;           // seam vertices on each side of a tangent chord
  std::vector<int> loops_[2];        // each part's loop (its vertices in the part's numbering)
  Part_field field_[2];
  Curve_frames border_frames_[2];     // of border A and border B, at the seam vertices
  std::array<std::vector<double>, 2> lean_; // each part's lean at the seam vertices (leans())
};

} // namespace internal
} // namespace Poisson_mesh_editing

#endif // PME_INTERNAL_MERGING_SEAM_FIELDS_H
