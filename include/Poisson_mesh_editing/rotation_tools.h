// Copyright (c) 2026 The Poisson_mesh_editing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PME_ROTATION_TOOLS_H
#define PME_ROTATION_TOOLS_H

/// \file rotation_tools.h
/// Tools on 3x3 linear maps and rotations: polar decomposition, rotation vectors, quaternion averages.

// Small, independent tools on 3x3 linear maps and rotations. Every
// algorithm builds its per-face maps from these.
//
// Each function is a template with one defaulted, unused parameter: a
// compiler instantiates the Eigen code (SVD, quaternion and angle-axis
// conversions) of a non-template inline function in every translation
// unit that includes it, called or not; of a template, only where it is
// called. Calls are unchanged.

#include <Poisson_mesh_editing/exceptions.h>
#include <Poisson_mesh_editing/internal/base/small_symmetric_eigen.h>
#include <Poisson_mesh_editing/method_choices.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <Eigen/LU>
#include <Eigen/SVD>

#include <cmath>
#include <string>
#include <vector>

namespace Poisson_mesh_editing {

/// \ingroup PkgPoissonMeshEditingRotations
/// The frame `[p1 - p0, p2 - p0, n]` of a triangle (columns), `n` its unit
/// normal. For a degenerate triangle `n` is zero and the frame singular.
template <class = void>
inline Eigen::Matrix3d face_frame(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1,
                                  const Eigen::Vector3d& p2)
{
  Eigen::Matrix3d F;
  F.col(0) = p1 - p0;
  F.col(1) = p2 - p0;
  const Eigen::Vector3d c = F.col(0).cross(F.col(1));
  const double len = c.norm();
  F.col(2) = len > 0.0 ? Eigen::Vector3d(c / len) : Eigen::Vector3d::Zero();
  return F;
}

/// \ingroup PkgPoissonMeshEditingRotations
/// The linear map `H = F1 F0^-1` that takes the source triangle
/// `(p0, p1, p2)` onto the target triangle `(q0, q1, q2)`: both edges and
/// the unit normal. Returns false (and leaves `H` unchanged) when the
/// source triangle is degenerate.
template <class = void>
inline bool deformation_gradient(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1,
                                 const Eigen::Vector3d& p2, const Eigen::Vector3d& q0,
                                 const Eigen::Vector3d& q1, const Eigen::Vector3d& q2,
                                 Eigen::Matrix3d& H)
{
  const Eigen::Matrix3d F0 = face_frame(p0, p1, p2);
  if(F0.col(2).squaredNorm() == 0.0) return false;
  const Eigen::Matrix3d F1 = face_frame(q0, q1, q2);
  // det F0 = |e1 x e2| (the third column is the unit normal): degenerate
  // when it is below rounding of |e1| |e2| (a relative test, as a pivoted
  // LU's is), else the closed-form inverse.
  const double det = F0.col(0).cross(F0.col(1)).norm();
  if(!(det > 1e-15 * F0.col(0).norm() * F0.col(1).norm())) return false;
  H = F1 * F0.inverse();
  return true;
}

/// \ingroup PkgPoissonMeshEditingRotations
/// Result of `polar_decomposition()`: `H = R S` with `R` a proper rotation.
struct Polar_decomposition
{
  Eigen::Matrix3d R;  ///< proper rotation (det +1)
  Eigen::Matrix3d S;  ///< symmetric; positive semidefinite unless `reflection`
  bool reflection;    ///< true when det H < 0: `S` then has one negative eigenvalue
};

/// \ingroup PkgPoissonMeshEditingRotations
/// Polar decomposition `H = R S` with `R` a proper rotation, from the SVD
/// `H = U Sigma V^T`. When det H < 0 no proper rotation with a positive
/// `S` exists; the smallest singular direction is then reflected in `S`
/// (deterministically) and `reflection` is set.
template <class = void>
inline Polar_decomposition polar_decomposition(const Eigen::Matrix3d& H)
{
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(H, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d U = svd.matrixU();
  const Eigen::Matrix3d V = svd.matrixV();
  Eigen::Vector3d sigma = svd.singularValues();
  Polar_decomposition out;
  out.reflection = false;
  if((U * V.transpose()).determinant() < 0.0)
  {
    U.col(2) = -U.col(2);
    sigma[2] = -sigma[2];
    out.reflection = true;
  }
  out.R = U * V.transpose();
  out.S = V * sigma.asDiagonal() * V.transpose();
  return out;
}

/// \ingroup PkgPoissonMeshEditingRotations
/// The rotation nearest to `H` (the one maximizing `trace(R^T H)`, the `R`
/// of `polar_decomposition(H)` when `det H > 0`), by Newton's method on the
/// rotation from `q`, which is updated in place. With `M = R^T H`, `S` its
/// symmetric part and `v` the axial vector of `M - M^T`, the step turns `R`
/// by `omega = (trace(S) I - S)^-1 v` in its own frame (the maximizer of
/// the second-order model of `trace(R^T H)`); where that matrix is not
/// positive definite (far from the answer) it takes the scalar step
/// `v / |trace M|` of Müller et al. (2016) instead. From a nearby `q` (the
/// last iteration's, in a local-global loop) one or two steps suffice,
/// also for the nearly rank-2 `H` of a flat vertex ring, where the scalar
/// step alone converges slowly. Stops when a step turns by less than
/// `tolerance` radians or after `max_steps`; returns the steps taken.
template <class = void>
inline int nearest_rotation(const Eigen::Matrix3d& H, Eigen::Quaterniond& q, int max_steps = 20,
                            double tolerance = 1e-9)
{
  int step = 0;
  // Every threshold relative to H's size: the answer does not depend on
  // the scale of H (a face gradient summed over areas scales with them).
  const double size = H.norm();
  if(!(size > 0.0)) return 0; // no information: q stays
  for(; step < max_steps; ++step)
  {
    const Eigen::Matrix3d M = q.toRotationMatrix().transpose() * H;
    const Eigen::Vector3d v(M(2, 1) - M(1, 2), M(0, 2) - M(2, 0), M(1, 0) - M(0, 1));
    const Eigen::Matrix3d S = 0.5 * (M + M.transpose());
    const Eigen::Matrix3d A = S.trace() * Eigen::Matrix3d::Identity() - S;
    // A is symmetric: positive definite when its leading minors are (then
    // Eigen inverts the 3 x 3 by cofactors).
    const double m1 = A(0, 0), m2 = A(0, 0) * A(1, 1) - A(0, 1) * A(0, 1), det = A.determinant();
    const double small = 1e-12 * (size + std::abs(S.trace()));
    const bool newton = m1 > small && m2 > small * small && det > small * small * small;
    Eigen::Vector3d omega;
    if(newton)
      omega = A.inverse() * v;
    else
      omega = v / (std::abs(M.trace()) + 1e-12 * size);
    const double angle = omega.norm();
    if(!(angle > tolerance)) break; // also stops on a NaN
    // The turn's quaternion (cos(a/2), sin(a/2) axis); by its Taylor series
    // below 0.01 rad (error under 1e-11), which saves a sincos per step.
    Eigen::Quaterniond turn;
    if(angle < 0.01)
    {
      const double a2 = angle * angle;
      turn.w() = 1.0 - a2 / 8.0;
      turn.vec() = (0.5 - a2 / 48.0) * omega;
    }
    else
      turn = Eigen::Quaterniond(Eigen::AngleAxisd(std::min(angle, 1.0), omega / angle)); // at most a radian a step
    q = (q * turn).normalized();
    // Newton converges quadratically: after a step this small the next
    // would be below 1e-8 rad; stop without computing it.
    if(newton && angle < 1e-4 && tolerance >= 1e-8) return step + 1;
  }
  return step;
}

/// \ingroup PkgPoissonMeshEditingRotations
/// The rotation nearest to a face's deformation gradient, in closed form:
/// `J` maps the plane orthogonal to the unit normal `n0` into the plane
/// orthogonal to the unit normal `n1` (and `n0` to zero), as the gradient
/// of the deformed positions on a face does; the result maximizes
/// `trace(R^T J)` among the rotations taking `n0` to `n1`. It equals the
/// `R` of `polar_decomposition(J + n1 n0^T)` when `J` keeps the face's
/// orientation, and costs no SVD: in orthonormal bases of the two planes
/// `J` is a 2 x 2 matrix `A`, whose nearest rotation turns by
/// `atan2(A_10 - A_01, A_00 + A_11)`. `alignment`, when given, receives
/// `trace(R^T J)` (the local-global energy needs it).
template <class = void>
inline Eigen::Matrix3d nearest_face_rotation(const Eigen::Matrix3d& J, const Eigen::Vector3d& n0,
                                             const Eigen::Vector3d& n1, double* alignment = nullptr)
{
  const Eigen::Vector3d t1 = n0.unitOrthogonal(), t2 = n0.cross(t1);
  const Eigen::Vector3d u1 = n1.unitOrthogonal(), u2 = n1.cross(u1);
  const Eigen::Vector3d Jt1 = J * t1, Jt2 = J * t2;
  const double c = u1.dot(Jt1) + u2.dot(Jt2), s = u2.dot(Jt1) - u1.dot(Jt2);
  const double r = std::sqrt(c * c + s * s);
  const double cs = r > 0.0 ? c / r : 1.0, sn = r > 0.0 ? s / r : 0.0;
  if(alignment) *alignment = r;
  return cs * (u1 * t1.transpose() + u2 * t2.transpose()) + sn * (u2 * t1.transpose() - u1 * t2.transpose()) +
         n1 * n0.transpose();
}

namespace internal {
// Whether two rotations differ by more than 90 degrees.
template <class Scalar>
bool turned_apart(const Eigen::Quaternion<Scalar>& a, const Eigen::Quaternion<Scalar>& b)
{
  return std::abs(a.dot(b)) < Scalar(0.70710678118654752); // cos(angle / 2) < cos 45
}
template <class = void>
inline bool turned_apart(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b)
{
  return a.cwiseProduct(b).sum() < 1.0; // trace(a^T b) = 1 + 2 cos(angle)
}
} // namespace internal

/// \ingroup PkgPoissonMeshEditingRotations
/// The number of faces turned by more than 90 degrees from an edge
/// neighbour (`face_neighbours`, from `face_adjacency()`, or any container
/// with `size()` whose element `f` is a range of face `f`'s neighbours), given each
/// face's rotation (the rotation of its deformation gradient, as
/// `Eigen::Quaterniond`, `Eigen::Quaternionf` or `Eigen::Matrix3d`): the folds of a deformation.
/// A smooth deformation turns neighbours by a few degrees; a crease folded
/// flat turns them by nearly 180.
template <class Rotation, class FaceNeighbours>
std::size_t count_folded_faces(const std::vector<Rotation>& face_rotations, const FaceNeighbours& face_neighbours)
{
  std::size_t folded = 0;
  for(std::size_t f = 0; f < face_rotations.size() && f < face_neighbours.size(); ++f)
    for(int g : face_neighbours[f])
      if(internal::turned_apart(face_rotations[f], face_rotations[std::size_t(g)]))
      {
        ++folded;
        break;
      }
  return folded;
}

/// \ingroup PkgPoissonMeshEditingRotations
/// The rotation vector (axis times angle, angle in [0, pi]) of a rotation.
template <class = void>
inline Eigen::Vector3d rotation_vector(const Eigen::Matrix3d& R)
{
  const Eigen::AngleAxisd aa(R);
  return aa.axis() * aa.angle();
}

/// \ingroup PkgPoissonMeshEditingRotations
/// The rotation of a rotation vector (exponential map); any angle.
template <class = void>
inline Eigen::Matrix3d rotation_from_vector(const Eigen::Vector3d& v)
{
  const double a = v.norm();
  if(a == 0.0) return Eigen::Matrix3d::Identity();
  return Eigen::AngleAxisd(a, v / a).toRotationMatrix();
}

/// \ingroup PkgPoissonMeshEditingRotations
/// Among the rotation vectors of the same rotation as `v` (its axis times
/// angle + 2 pi k, for every integer k), the one closest to `reference`.
/// Used to choose consistent angle branches on neighbouring faces.
template <class = void>
inline Eigen::Vector3d closest_equivalent_rotation_vector(const Eigen::Vector3d& v,
                                                          const Eigen::Vector3d& reference)
{
  const double a = v.norm();
  const double two_pi = 2.0 * M_PI;
  if(a == 0.0)
  {
    // The identity: every multiple of 2 pi about any axis; the closest lies
    // along `reference`.
    const double r = reference.norm();
    if(r == 0.0) return v;
    const double k = std::round(r / two_pi);
    return reference / r * (k * two_pi);
  }
  const Eigen::Vector3d axis = v / a;
  // |axis (a + 2 pi k) - ref|^2 is minimised where a + 2 pi k is nearest axis.ref.
  const double k = std::round((axis.dot(reference) - a) / two_pi);
  return axis * (a + two_pi * k);
}

/// \ingroup PkgPoissonMeshEditingRotations
/// `R^t`: the rotation about the same axis by `t` times the angle of the
/// rotation vector `v` (which may exceed pi, to follow a chosen branch).
template <class = void>
inline Eigen::Matrix3d rotation_power(const Eigen::Vector3d& v, double t)
{
  return rotation_from_vector(t * v);
}

/// \ingroup PkgPoissonMeshEditingRotations
/// `R^t` for a rotation matrix, along the shortest arc (angle in [0, pi]).
template <class = void>
inline Eigen::Matrix3d rotation_power(const Eigen::Matrix3d& R, double t)
{
  return rotation_power(rotation_vector(R), t);
}

/// \ingroup PkgPoissonMeshEditingRotations
/// Spherical linear interpolation between unit quaternions along the
/// shorter arc: `t = 0` gives `q0`, `t = 1` gives `q1` (up to sign).
template <class = void>
inline Eigen::Quaterniond slerp(const Eigen::Quaterniond& q0, const Eigen::Quaterniond& q1,
                                double t)
{
  return q0.slerp(t, q1);
}

/// \ingroup PkgPoissonMeshEditingRotations
/// The unit quaternion maximizing `q^T M q` for a symmetric positive
/// semidefinite moment matrix `M = sum_i w_i q_i q_i^T` (coefficients in
/// Eigen's `x, y, z, w` order): the order- and sign-independent average of
/// the `q_i` (Markley et al. 2007). Power iteration from `seed` (which also
/// fixes the sign of the result: same hemisphere), with a full eigensolver
/// when it does not converge (a nearly repeated top eigenvalue). Returns
/// `seed` normalized when `M` is zero.
template <class = void>
inline Eigen::Quaterniond quaternion_average_from_moment(const Eigen::Matrix4d& M,
                                                         const Eigen::Quaterniond& seed)
{
  Eigen::Vector4d v = seed.coeffs().normalized();
  bool converged = false;
  for(int it = 0; it < 64; ++it)
  {
    Eigen::Vector4d next = M * v;
    const double l = next.norm();
    if(!(l > 0.0)) break;
    next /= l;
    const double change = (next - v).squaredNorm();
    v = next;
    if(change < 1e-26) { converged = true; break; }
  }
  if(!converged && M.squaredNorm() > 0.0)
  {
    Eigen::Vector4d d;
    Eigen::Matrix4d V;
    internal::small_symmetric_eigen(M, d, V);
    Eigen::Index top = 0;
    for(Eigen::Index k = 1; k < 4; ++k)
      if(d[k] > d[top]) top = k;
    v = V.col(top);
  }
  if(v.dot(seed.coeffs()) < 0.0) v = -v;
  Eigen::Quaterniond out;
  out.coeffs() = v.normalized();
  return out;
}



namespace internal {

// The weighted geodesic (Karcher) mean of `k` unit quaternions from the
// start `m` (the chordal mean, close to it): Newton's iteration on SO(3),
// m <- m exp(sum w_i log(m^-1 q_i) / sum w_i), until a step turns by less
// than 1e-12 rad (a few steps; for two rotations the answer is their slerp
// by the weight).
template <class = void>
inline Eigen::Quaterniond geodesic_mean(const Eigen::Quaterniond* q, const double* w, std::size_t k,
                                        Eigen::Quaterniond m)
{
  for(int step = 0; step < 16; ++step)
  {
    Eigen::Vector3d mean_log = Eigen::Vector3d::Zero();
    double total = 0.0;
    for(std::size_t i = 0; i < k; ++i)
    {
      if(!(w[i] > 0.0)) continue;
      Eigen::Quaterniond d = m.conjugate() * q[i];
      if(d.w() < 0.0) d.coeffs() = -d.coeffs(); // the shorter way round
      const double s = d.vec().norm();
      if(s > 0.0) mean_log += (w[i] * 2.0 * std::atan2(s, d.w()) / s) * d.vec();
      total += w[i];
    }
    mean_log /= total;
    const double angle = mean_log.norm();
    if(!(angle > 1e-12)) break; // also stops on a NaN
    m = (m * Eigen::Quaterniond(Eigen::AngleAxisd(angle, mean_log / angle))).normalized();
  }
  return m;
}

// The one weighted rotation average behind the public averages, the
// deformation's propagation and merging: `k` unit quaternions `q` with
// weights `w` (non-negative; zero weights are skipped). One input of
// positive weight is returned as it is.
template <class = void>
inline Eigen::Quaterniond average_rotations(const Eigen::Quaterniond* q, const double* w, std::size_t k,
                                            Quaternion_averaging how)
{
  std::size_t best = 0, used = 0;
  for(std::size_t i = 0; i < k; ++i)
    if(w[i] > 0.0) { ++used; if(w[i] > w[best] || w[best] == 0.0) best = i; }
  if(used == 1) return q[best];
  if(how == Quaternion_averaging::Sequential_slerp)
  {
    Eigen::Quaterniond acc = q[best];
    double total = 0.0;
    for(std::size_t i = 0; i < k; ++i)
    {
      if(!(w[i] > 0.0)) continue;
      total += w[i];
      acc = total == w[i] ? q[i] : slerp(acc, q[i], w[i] / total);
    }
    return acc;
  }
  Eigen::Matrix4d M = Eigen::Matrix4d::Zero();
  for(std::size_t i = 0; i < k; ++i)
    if(w[i] > 0.0) M.noalias() += w[i] * q[i].coeffs() * q[i].coeffs().transpose();
  const Eigen::Quaterniond chordal = quaternion_average_from_moment(M, q[best]);
  return how == Quaternion_averaging::Geodesic ? geodesic_mean(q, w, k, chordal) : chordal;
}

// Checks of the public averages: sizes and weights; returns the inputs normalized.
template <class = void>
inline std::vector<Eigen::Quaterniond> checked_rotations(const std::vector<Eigen::Quaterniond>& q,
                                                         const std::vector<double>& w, const char* what)
{
  if(q.size() != w.size() || q.empty())
    throw Invalid_input(std::string(what) + ": " + std::to_string(q.size()) + " quaternions and " +
                        std::to_string(w.size()) + " weights");
  double total = 0.0;
  for(std::size_t i = 0; i < q.size(); ++i)
  {
    if(!(w[i] >= 0.0))
      throw Invalid_input(std::string(what) + ": weight " + std::to_string(i) + " is negative or NaN");
    total += w[i];
  }
  if(!(total > 0.0)) throw Invalid_input(std::string(what) + ": the weights sum to zero");
  std::vector<Eigen::Quaterniond> n(q.size());
  for(std::size_t i = 0; i < q.size(); ++i) n[i] = q[i].normalized();
  return n;
}

} // namespace internal

/// \ingroup PkgPoissonMeshEditingRotations
/// Weighted average of unit quaternions, independent of their order and of
/// their signs: the dominant eigenvector of `sum_i w_i q_i q_i^T` (Markley
/// et al. 2007), in the hemisphere of the largest-weight input. Throws
/// `Invalid_input` on a size mismatch, a negative weight or weights that
/// sum to zero.
template <class = void>
inline Eigen::Quaterniond weighted_quaternion_average(const std::vector<Eigen::Quaterniond>& q,
                                                      const std::vector<double>& w)
{
  const std::vector<Eigen::Quaterniond> n = internal::checked_rotations(q, w, "weighted_quaternion_average");
  return internal::average_rotations(n.data(), w.data(), n.size(), Quaternion_averaging::Order_independent);
}

/// \ingroup PkgPoissonMeshEditingRotations
/// The weighted geodesic (Karcher) mean of unit quaternions: the rotation
/// `m` minimizing `sum_i w_i angle(m, q_i)^2`, found by Newton's iteration
/// from the eigenvector average (`weighted_quaternion_average`); between
/// two rotations it is their spherical linear interpolation by the
/// weights. Independent of order and signs (each input is taken the
/// shorter way round from the mean). Throws `Invalid_input` on a size
/// mismatch, a negative weight or weights that sum to zero.
template <class = void>
inline Eigen::Quaterniond geodesic_quaternion_average(const std::vector<Eigen::Quaterniond>& q,
                                                      const std::vector<double>& w)
{
  const std::vector<Eigen::Quaterniond> n = internal::checked_rotations(q, w, "geodesic_quaternion_average");
  return internal::average_rotations(n.data(), w.data(), n.size(), Quaternion_averaging::Geodesic);
}

/// \ingroup PkgPoissonMeshEditingRotations
/// The weighted average of unit quaternions the way Yu et al. (2004,
/// footnote 3) define it: a sequence of spherical linear interpolations in
/// the given order, `a_1 = q_1`, `a_k = slerp(a_{k-1}, q_k, w_k / (w_1 + .. + w_k))`.
/// The result depends on the order of the inputs; zero weights are skipped.
/// Throws `Invalid_input` on a size mismatch, a negative weight or weights
/// that sum to zero.
template <class = void>
inline Eigen::Quaterniond sequential_slerp_average(const std::vector<Eigen::Quaterniond>& q,
                                                   const std::vector<double>& w)
{
  const std::vector<Eigen::Quaterniond> n = internal::checked_rotations(q, w, "sequential_slerp_average");
  return internal::average_rotations(n.data(), w.data(), n.size(), Quaternion_averaging::Sequential_slerp);
}

/// \ingroup PkgPoissonMeshEditingRotations
/// Weighted geometric mean `exp(sum w_i log s_i / sum w_i)` of positive
/// scale factors. Throws `Invalid_input` on a non-positive scale, a
/// negative weight, or weights that sum to zero.
template <class = void>
inline double weighted_geometric_mean(const std::vector<double>& s, const std::vector<double>& w)
{
  if(s.size() != w.size() || s.empty())
    throw Invalid_input("weighted_geometric_mean: " + std::to_string(s.size()) + " scales and " +
                        std::to_string(w.size()) + " weights");
  double acc = 0.0, total = 0.0;
  for(std::size_t i = 0; i < s.size(); ++i)
  {
    if(!(s[i] > 0.0) || !std::isfinite(s[i]))
      throw Invalid_input("weighted_geometric_mean: scale " + std::to_string(i) + " is not positive");
    if(!(w[i] >= 0.0))
      throw Invalid_input("weighted_geometric_mean: weight " + std::to_string(i) + " is negative or NaN");
    acc += w[i] * std::log(s[i]);
    total += w[i];
  }
  if(!(total > 0.0)) throw Invalid_input("weighted_geometric_mean: the weights sum to zero");
  return std::exp(acc / total);
}

/// \ingroup PkgPoissonMeshEditingRotations
/// The rotation of smallest angle taking the direction of `a` to that of
/// `b` (axis `a x b`). For opposite directions it is the half turn about an
/// axis orthogonal to `a`, chosen deterministically. Throws
/// `Invalid_input` if either vector is zero or not finite.
template <class = void>
inline Eigen::Matrix3d minimal_rotation(const Eigen::Vector3d& a, const Eigen::Vector3d& b)
{
  const double na = a.norm(), nb = b.norm();
  if(!(na > 0.0) || !(nb > 0.0) || !std::isfinite(na) || !std::isfinite(nb))
    throw Invalid_input("minimal_rotation: zero or non-finite direction");
  const Eigen::Vector3d u = a / na, v = b / nb;
  const Eigen::Vector3d c = u.cross(v);
  const double s = c.norm(), d = u.dot(v);
  if(s < 1e-12 && d > 0.0) return Eigen::Matrix3d::Identity();
  if(s < 1e-12)
  {
    // Antiparallel: any orthogonal axis works; take the one least aligned with u.
    Eigen::Index k;
    u.cwiseAbs().minCoeff(&k);
    const Eigen::Vector3d axis = u.cross(Eigen::Vector3d::Unit(k)).normalized();
    return Eigen::AngleAxisd(M_PI, axis).toRotationMatrix();
  }
  return Eigen::AngleAxisd(std::atan2(s, d), c / s).toRotationMatrix();
}

} // namespace Poisson_mesh_editing

#endif // PME_ROTATION_TOOLS_H
