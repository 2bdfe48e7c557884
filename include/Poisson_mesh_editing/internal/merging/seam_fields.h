// Copyright (c) 2026 The Poisson_mesh_editing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PME_INTERNAL_MERGING_SEAM_FIELDS_H
#define PME_INTERNAL_MERGING_SEAM_FIELDS_H

// Merging, step 3 (how merging chooses its per-face maps): the frames of
// each part's seam turn to those of the placed seam; each part carries the
// change inward as one editable closed-curve condition of the deformation
// core, blended with the identity by its strength; a face's map averages
// its corners' rotations (quaternion moment) times their mean log-scale.

#include <Poisson_mesh_editing/deformation_settings.h>
#include <Poisson_mesh_editing/internal/deformation/Deformation_core.h>
#include <Poisson_mesh_editing/internal/merging/Merge_data.h>
#include <Poisson_mesh_editing/internal/parallel.h>
#include <Poisson_mesh_editing/rotation_tools.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

namespace Poisson_mesh_editing {
namespace internal {

template <class SolverTraits>
class Seam_fields
{
public:
  // A deformation of each part with its loop as one editable closed curve:
  // its propagation carries the seam's frame changes inward.
  void build(const Merge_data& mg)
  {
    if(mg.settings.mode == Editing_mode::Naive) return;
    const Merge_part* parts[2] = {&mg.A, &mg.B};
    const std::vector<int>* loops[2] = {&mg.LA, &mg.LB};
    for(int side = 0; side < 2; ++side)
    {
      Part_field& pf = field_[side];
      const Merge_part& p = *parts[side];
      Deformation_settings ds;
      ds.distances = mg.settings.distances;
      pf.deformation = std::make_unique<Part_deformation>(p.X, p.F, ds, SolverTraits());
      pf.condition = pf.deformation->add(Condition_kind::Editable, *loops[side], Condition_shape::Closed_curve,
                                         mg.settings.propagation);
      const Condition_data& d = pf.deformation->condition(pf.condition);
      for(std::size_t k = 0; k < d.vertices.size(); ++k) pf.frames.push_back(d.R[k] * d.F0[k]);
    }
  }

  // Rotation and scale of each seam vertex, from the frames of side `side`'s
  // seam to those of the placed seam x (rows 0 .. S-1).
  void seam_changes(const Merge_data& mg, int side, const Eigen::MatrixXd& x, std::vector<Eigen::Quaterniond>& q, std::vector<double>& s) const
  {
    const std::size_t S = mg.seam.size();
    const int k = std::max(1, int(std::lround(mg.settings.tangent_window * double(S))));
    auto curve = [&](int which, std::size_t i) -> Eigen::Vector3d {
      return which == 2 ? Eigen::Vector3d(x.row(Eigen::Index(i)).transpose()) : mg.seam[i].rest[which];
    };
    auto newell = [&](int which) {
      Eigen::Vector3d c = Eigen::Vector3d::Zero(), n = Eigen::Vector3d::Zero();
      for(std::size_t i = 0; i < S; ++i) c += curve(which, i);
      c /= double(S);
      for(std::size_t i = 0; i < S; ++i) n += (curve(which, i) - c).cross(curve(which, (i + 1) % S) - c);
      return n.norm() > 0.0 ? Eigen::Vector3d(n.normalized()) : Eigen::Vector3d::UnitZ();
    };
    const Eigen::Vector3d n_side = newell(side), n_seam = newell(2);
    auto frame = [&](int which, std::size_t i, const Eigen::Vector3d& nrm, double& chord) {
      const Eigen::Vector3d d = curve(which, (i + std::size_t(k)) % S) - curve(which, (i + S - std::size_t(k) % S) % S);
      chord = d.norm();
      Eigen::Vector3d tg = d, nn = nrm - nrm.dot(d.normalized()) * d.normalized();
      Eigen::Matrix3d F = Eigen::Matrix3d::Identity();
      if(!(chord > 0.0) || !(nn.norm() > 1e-9)) { chord = 0.0; return F; }
      F.col(0) = nn.normalized();
      F.col(1) = tg.normalized();
      F.col(2) = F.col(0).cross(F.col(1));
      return F;
    };
    q.assign(S, Eigen::Quaterniond::Identity());
    s.assign(S, 1.0);
    for(std::size_t i = 0; i < S; ++i)
    {
      double c0 = 0.0, c1 = 0.0;
      const Eigen::Matrix3d F0 = frame(side, i, n_side, c0), F1 = frame(2, i, n_seam, c1);
      if(!(c0 > 0.0) || !(c1 > 0.0)) continue;
      q[i] = Eigen::Quaterniond(F1 * F0.transpose()).normalized();
      s[i] = c1 / c0;
    }
  }

  // Per-face maps s R of the propagated changes (identity in naive mode).
  std::vector<Eigen::Matrix3d> face_maps(const Merge_data& mg, const Eigen::MatrixXd& x)
  {
    std::vector<Eigen::Matrix3d> maps(mg.faces.size(), Eigen::Matrix3d::Identity());
    if(mg.settings.mode == Editing_mode::Naive) return maps;
    const std::size_t S = mg.seam.size();
    // per side, the rotation and scale of every merged vertex of that side
    std::vector<Eigen::Quaterniond> vq[2];
    std::vector<double> vs[2];
    for(int side = 0; side < 2; ++side)
    {
      std::vector<Eigen::Quaterniond> sq;
      std::vector<double> ss;
      seam_changes(mg, side, x, sq, ss);
      vq[side].assign(mg.n, Eigen::Quaterniond::Identity());
      vs[side].assign(mg.n, 1.0);
      for(std::size_t i = 0; i < S; ++i) { vq[side][i] = sq[i]; vs[side][i] = ss[i]; }
      const Part_field& pf = field_[side];
      const std::vector<int>& L = side == 0 ? mg.LA : mg.LB;
      for(std::size_t k = 0; k < L.size(); ++k)
      {
        const std::size_t seam = std::size_t(mg.map[side][std::size_t(L[k])]);
        pf.deformation->conditions().set_frame(pf.condition, std::size_t(L[k]), sq[seam].toRotationMatrix() * pf.frames[k],
                                               ss[seam]);
      }
      pf.deformation->propagate_changes();
      const std::vector<Eigen::Quaterniond>& pq = pf.deformation->vertex_rotations();
      const std::vector<double>& ps = pf.deformation->vertex_scales();
      const std::vector<double>& strength = pf.deformation->condition(pf.condition).strength;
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
        l += std::log(vs[c.side][std::size_t(m)]) / 3.0;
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
  using Part_deformation = Deformation_core<SolverTraits>;
  struct Part_field
  {
    std::unique_ptr<Part_deformation> deformation;
    std::size_t condition = 0;
    std::vector<Eigen::Matrix3d> frames; // original frames of the loop vertices
  };
  Part_field field_[2];
};

} // namespace internal
} // namespace Poisson_mesh_editing

#endif // PME_INTERNAL_MERGING_SEAM_FIELDS_H
