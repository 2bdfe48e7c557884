// Copyright (c) 2026 The Poisson_mesh_editing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PME_INTERNAL_DEFORMATION_CONDITION_SET_H
#define PME_INTERNAL_DEFORMATION_CONDITION_SET_H

// The generalized boundary conditions BC = (I, P, F, S, R) of Yu et al.
// (2004, 3.2) on index arrays: the registry of conditions, the checks of
// their shapes, their original frames and the edit operations. It knows no
// mesh type and solves nothing.

#include <Poisson_mesh_editing/deformation_settings.h>
#include <Poisson_mesh_editing/exceptions.h>
#include <Poisson_mesh_editing/rotation_tools.h>
#include <Poisson_mesh_editing/topology.h>
#include <Poisson_mesh_editing/types.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace Poisson_mesh_editing {
namespace internal {

// The original shape a deformation starts from, with what every part reads of it.
struct Deformation_domain
{
  Deformation_domain(Point_matrix X, std::vector<Triangle> F) : X0(std::move(X)), faces(std::move(F))
  {
    rings = vertex_ring_lists(size(), faces);
  }
  std::size_t size() const { return std::size_t(X0.rows()); }

  // The area-weighted normals (not normalized) of some vertices, by one
  // pass over the faces: only a condition's frames need them, when it is
  // added, and at ten million vertices all of them would take 240 MB.
  std::vector<Eigen::Vector3d> vertex_normals(const std::vector<int>& vertices) const
  {
    std::vector<int> slot(size(), -1);
    for(std::size_t k = 0; k < vertices.size(); ++k) slot[std::size_t(vertices[k])] = int(k);
    std::vector<Eigen::Vector3d> normals(vertices.size(), Eigen::Vector3d::Zero());
    for(const Triangle& t : faces)
    {
      if(slot[std::size_t(t[0])] < 0 && slot[std::size_t(t[1])] < 0 && slot[std::size_t(t[2])] < 0) continue;
      const Eigen::Vector3d a = X0.row(t[0]), b = X0.row(t[1]), c = X0.row(t[2]);
      const Eigen::Vector3d area_normal = (b - a).cross(c - a);
      for(int v : t)
        if(slot[std::size_t(v)] >= 0) normals[std::size_t(slot[std::size_t(v)])] += area_normal;
    }
    return normals;
  }

  Point_matrix X0;
  std::vector<Triangle> faces;
  Flat_lists rings; // sorted neighbours
};

// One condition: its vertices, their original and current positions,
// frames and scales, and what the propagation caches of it.
struct Condition_data
{
  bool alive = true;
  Condition_kind kind = Condition_kind::Fixed;
  Condition_shape shape = Condition_shape::Region;
  Propagation_settings propagation;
  std::vector<int> vertices;
  std::vector<Eigen::Vector3d> P0, P;
  std::vector<Eigen::Matrix3d> F0, R;   // original frames; rotations of the edit
  std::vector<double> s, arc;           // scales; curve parameter in [0, 1]
  std::vector<char> moved;              // moved individually (move_vertex)
  // Made by the propagation from the original mesh.
  std::vector<double> dmin, strength;
  std::vector<int> nearest;
  double radius = 0.0, sigma = 0.0;
  std::vector<int> samples;             // distance sources: positions in `vertices`
  std::vector<int> cell;                // per constrained vertex: its sample slot
  std::vector<float> weights;           // n x samples, rows normalized
  bool weights_ready = false;
};

// [normal, tangent, binormal] from a normal and a tangent direction, with
// a deterministic tangent when the direction is parallel to the normal.
template <class = void>
inline Eigen::Matrix3d orthonormal_frame(Eigen::Vector3d nrm, Eigen::Vector3d dir)
{
  if(!(nrm.norm() > 0.0)) nrm = Eigen::Vector3d::UnitZ();
  nrm.normalize();
  const double length = dir.norm();
  dir -= dir.dot(nrm) * nrm;
  if(!(dir.norm() > 1e-12 * length)) // along the normal (or zero), at any scale
  {
    Eigen::Index k;
    nrm.cwiseAbs().minCoeff(&k);
    dir = nrm.cross(Eigen::Vector3d::Unit(k));
  }
  dir.normalize();
  Eigen::Matrix3d F;
  F.col(0) = nrm;
  F.col(1) = dir;
  F.col(2) = nrm.cross(dir);
  return F;
}

// A template with one defaulted, unused parameter (used as `Condition_set<>`):
// its member functions are compiled only where the deformation is
// instantiated, not in every translation unit that includes this header.
template <class = void>
class Condition_set
{
public:
  using Condition = std::size_t;

  explicit Condition_set(const Deformation_domain& domain)
    : domain_(domain), owner_(domain.size(), -1), slot_(domain.size(), -1)
  {}

  std::size_t size() const { return conditions_.size(); }
  // The condition owning vertex i, or -1.
  int owner(std::size_t i) const { return owner_[i]; }
  const std::vector<Condition_data>& all() const { return conditions_; }
  std::vector<Condition_data>& all() { return conditions_; }

  // Adds a condition over vertex indices; checks them and the declared shape.
  Condition add(Condition_kind kind, std::vector<int> vertices, Condition_shape shape, const Propagation_settings& p)
  {
    check_propagation_settings(p);
    Condition_data d;
    d.kind = kind;
    d.shape = shape;
    d.propagation = p;
    const std::size_t n = domain_.size();
    std::vector<char> mine(n, 0);
    for(int i : vertices)
    {
      if(i < 0 || std::size_t(i) >= n)
        throw Invalid_input("condition: vertex index " + std::to_string(i) + " is out of range (" + std::to_string(n) +
                            " vertices)");
      if(mine[std::size_t(i)]) throw Invalid_input("condition: vertex " + std::to_string(i) + " is given twice");
      if(owner_[std::size_t(i)] >= 0)
        throw Invalid_input("condition: vertex " + std::to_string(i) + " is already in condition " +
                            std::to_string(owner_[std::size_t(i)]));
      mine[std::size_t(i)] = 1;
    }
    d.vertices = std::move(vertices);
    check_shape(d);
    if(domain_.rings[std::size_t(d.vertices.front())].empty())
      throw Invalid_input("condition: vertex " + std::to_string(d.vertices.front()) + " is on no face");

    const std::size_t m = d.vertices.size();
    d.P0.resize(m);
    for(std::size_t k = 0; k < m; ++k) d.P0[k] = domain_.X0.row(d.vertices[k]).transpose();
    d.P = d.P0;
    d.R.assign(m, Eigen::Matrix3d::Identity());
    d.s.assign(m, 1.0);
    d.moved.assign(m, 0);
    build_frames(d);
    const Condition id = conditions_.size();
    for(std::size_t k = 0; k < m; ++k)
    {
      owner_[std::size_t(d.vertices[k])] = int(id);
      slot_[std::size_t(d.vertices[k])] = int(k);
    }
    conditions_.push_back(std::move(d));
    return id;
  }

  void remove(Condition c)
  {
    Condition_data& d = at(c);
    for(int v : d.vertices) { owner_[std::size_t(v)] = -1; slot_[std::size_t(v)] = -1; }
    d = Condition_data();
    d.alive = false;
  }

  const Condition_data& at(Condition c) const
  {
    if(c >= conditions_.size() || !conditions_[c].alive)
      throw Invalid_input("condition " + std::to_string(c) + " does not exist");
    return conditions_[c];
  }
  Condition_data& at(Condition c) { return const_cast<Condition_data&>(static_cast<const Condition_set&>(*this).at(c)); }

  // The position of vertex i in condition c (Invalid_input if it is not there).
  std::size_t slot_in(Condition c, std::size_t i) const
  {
    at(c);
    if(i >= domain_.size() || owner_[i] != int(c))
      throw Invalid_input("vertex " + std::to_string(i) + " is not in condition " + std::to_string(c));
    return std::size_t(slot_[i]);
  }

  std::size_t live() const
  {
    return std::size_t(std::count_if(conditions_.begin(), conditions_.end(), [](const Condition_data& d) { return d.alive; }));
  }

  bool any_moved() const
  {
    for(const Condition_data& d : conditions_)
      if(d.alive && std::find(d.moved.begin(), d.moved.end(), 1) != d.moved.end()) return true;
    return false;
  }

  // ---- edits (editable conditions only) ----

  void translate(Condition c, const Eigen::Vector3d& t)
  {
    Condition_data& d = editable(c, "translate");
    check_finite(t, "translate: the translation");
    std::vector<Eigen::Vector3d> P = d.P;
    for(Eigen::Vector3d& p : P) p += t;
    set_positions(d, std::move(P), "translate");
  }

  void rotate(Condition c, const Eigen::Matrix3d& R, const Eigen::Vector3d& centre)
  {
    Condition_data& d = editable(c, "rotate");
    check_rotation(R, "rotate");
    check_finite(centre, "rotate: the centre");
    std::vector<Eigen::Vector3d> P = d.P;
    for(Eigen::Vector3d& p : P) p = centre + R * (p - centre);
    set_positions(d, std::move(P), "rotate");
    for(Eigen::Matrix3d& r : d.R) r = R * r;
  }

  void scale(Condition c, double s, const Eigen::Vector3d& centre)
  {
    Condition_data& d = editable(c, "scale");
    if(!(s > 0.0) || !std::isfinite(s)) throw Invalid_input("scale: the factor must be positive and finite");
    check_finite(centre, "scale: the centre");
    std::vector<Eigen::Vector3d> P = d.P;
    for(Eigen::Vector3d& p : P) p = centre + s * (p - centre);
    set_positions(d, std::move(P), "scale");
    for(double& x : d.s) x *= s;
  }

  void transform(Condition c, const Eigen::Matrix4d& T)
  {
    Condition_data& d = editable(c, "transform");
    double s = 0.0;
    Eigen::Matrix3d R;
    similarity_parts(T, s, R);
    const Eigen::Matrix3d A = T.topLeftCorner<3, 3>();
    const Eigen::Vector3d t = T.topRightCorner<3, 1>();
    std::vector<Eigen::Vector3d> P = d.P;
    for(Eigen::Vector3d& p : P) p = A * p + t;
    set_positions(d, std::move(P), "transform");
    for(std::size_t k = 0; k < d.P.size(); ++k)
    {
      d.R[k] = R * d.R[k];
      d.s[k] *= s;
    }
  }

  void rotate_normals_about_tangents(Condition c, double angle, const std::function<double(double)>& profile)
  {
    Condition_data& d = editable(c, "rotate_normals_about_tangents");
    if(d.shape != Condition_shape::Open_curve && d.shape != Condition_shape::Closed_curve)
      throw Invalid_input("rotate_normals_about_tangents: condition " + std::to_string(c) + " is not a curve");
    if(!std::isfinite(angle)) throw Invalid_input("rotate_normals_about_tangents: the angle is not finite");
    for(std::size_t k = 0; k < d.P.size(); ++k)
    {
      const double a = angle * (profile ? profile(d.arc[k]) : 1.0);
      if(!std::isfinite(a))
        throw Invalid_input("rotate_normals_about_tangents: the profile is not finite at vertex " +
                            std::to_string(d.vertices[k]));
      const Eigen::Vector3d tangent = (d.R[k] * d.F0[k]).col(1);
      d.R[k] = Eigen::AngleAxisd(a, tangent).toRotationMatrix() * d.R[k];
    }
  }

  void move_vertex(Condition c, std::size_t i, const Eigen::Vector3d& p)
  {
    Condition_data& d = editable(c, "move_vertex");
    check_finite(p, "move_vertex: the position");
    check_magnitude(p, i, "move_vertex");
    const std::size_t k = slot_in(c, i);
    d.P[k] = p;
    d.moved[k] = 1;
  }

  void set_frame(Condition c, const Eigen::Matrix3d& frame, double scale)
  {
    Condition_data& d = editable(c, "set_frame");
    check_rotation(frame, "set_frame");
    check_scale(scale);
    for(std::size_t k = 0; k < d.P.size(); ++k) set_frame_at(d, k, frame, scale);
  }

  void set_frame(Condition c, std::size_t i, const Eigen::Matrix3d& frame, double scale)
  {
    Condition_data& d = editable(c, "set_frame");
    check_rotation(frame, "set_frame");
    check_scale(scale);
    set_frame_at(d, slot_in(c, i), frame, scale);
  }

  void reset(Condition c)
  {
    Condition_data& d = at(c);
    d.P = d.P0;
    std::fill(d.R.begin(), d.R.end(), Eigen::Matrix3d::Identity());
    std::fill(d.s.begin(), d.s.end(), 1.0);
    std::fill(d.moved.begin(), d.moved.end(), 0);
  }

  // ---- what a solve reads ----

  // Dirichlet values (the original positions, conditions' rows replaced)
  // and the constraint flags. Throws if no condition is alive.
  Eigen::MatrixXd constrained_values(std::vector<bool>& constrained) const
  {
    Eigen::MatrixXd x = domain_.X0;
    constrained.assign(domain_.size(), false);
    if(live() == 0) throw Invalid_input("deform: no boundary condition has been added");
    for(const Condition_data& d : conditions_)
    {
      if(!d.alive) continue;
      for(std::size_t k = 0; k < d.vertices.size(); ++k)
      {
        x.row(d.vertices[k]) = d.P[k].transpose();
        constrained[std::size_t(d.vertices[k])] = true;
      }
    }
    return x;
  }

  // The rotation and scale of every constrained vertex's frame change
  // (identity and 1 elsewhere).
  void constrained_changes(std::vector<Eigen::Quaterniond>& q, std::vector<double>& s) const
  {
    q.assign(domain_.size(), Eigen::Quaterniond::Identity());
    s.assign(domain_.size(), 1.0);
    for(const Condition_data& d : conditions_)
      if(d.alive)
        for(std::size_t k = 0; k < d.vertices.size(); ++k)
        {
          q[std::size_t(d.vertices[k])] = Eigen::Quaterniond(d.R[k]).normalized();
          s[std::size_t(d.vertices[k])] = d.s[k];
        }
  }

  // Individually moved vertices: the rotation fitting their one-ring from
  // the original shape to the intermediate shape Y.
  void refit_moved(const Point_matrix& Y, std::vector<Eigen::Quaterniond>& q) const
  {
    const Point_matrix& X0 = domain_.X0;
    for(const Condition_data& d : conditions_)
      if(d.alive)
        for(std::size_t k = 0; k < d.vertices.size(); ++k)
        {
          if(!d.moved[k]) continue;
          const int i = d.vertices[k];
          Eigen::Matrix3d H = Eigen::Matrix3d::Zero();
          for(int j : domain_.rings[std::size_t(i)]) H += (Y.row(j) - Y.row(i)).transpose() * (X0.row(j) - X0.row(i));
          q[std::size_t(i)] = Eigen::Quaterniond(polar_decomposition(H).R).normalized();
        }
  }

private:
  static void set_frame_at(Condition_data& d, std::size_t k, const Eigen::Matrix3d& frame, double scale)
  {
    d.R[k] = frame * d.F0[k].transpose();
    d.s[k] = scale;
    d.moved[k] = 0;
  }

  static void check_finite(const Eigen::Vector3d& v, const std::string& what)
  {
    if(!v.allFinite()) throw Invalid_input(what + " is not finite");
  }

  // A condition's vertex may not be moved beyond the coordinates a mesh
  // may have (check_coordinates()): the solve would overflow.
  static void check_magnitude(const Eigen::Vector3d& p, std::size_t vertex, const char* what)
  {
    for(int c = 0; c < 3; ++c)
      if(!std::isfinite(p[c]) || std::abs(p[c]) > max_coordinate_magnitude)
        throw Invalid_input(std::string(what) + ": vertex " + std::to_string(vertex) + " would move to the coordinate " +
                            internal::number_text(p[c]) + ", beyond the supported magnitude 1e70 (a smaller move)");
  }

  // The condition's new positions, if every one is in range (else none).
  static void set_positions(Condition_data& d, std::vector<Eigen::Vector3d>&& P, const char* what)
  {
    for(std::size_t k = 0; k < P.size(); ++k) check_magnitude(P[k], std::size_t(d.vertices[k]), what);
    d.P = std::move(P);
  }

  static void check_scale(double s)
  {
    if(!(s > 0.0) || !std::isfinite(s)) throw Invalid_input("set_frame: the scale must be positive and finite");
  }

  static void check_rotation(const Eigen::Matrix3d& R, const std::string& what)
  {
    if(!R.allFinite() || (R.transpose() * R - Eigen::Matrix3d::Identity()).norm() > 1e-6 || R.determinant() < 0.0)
      throw Invalid_input(what + ": the matrix is not a rotation (orthonormal, determinant +1)");
  }

  // T's linear part as s R; throws if it is not a similarity.
  static void similarity_parts(const Eigen::Matrix4d& T, double& s, Eigen::Matrix3d& R)
  {
    if(!T.allFinite()) throw Invalid_input("transform: the matrix is not finite");
    if((T.row(3) - Eigen::RowVector4d(0, 0, 0, 1)).norm() > 1e-9)
      throw Invalid_input("transform: the last row of the matrix must be 0 0 0 1");
    const Eigen::Matrix3d A = T.topLeftCorner<3, 3>();
    const double det = A.determinant();
    if(!(det > 0.0))
      throw Invalid_input("transform: the matrix is singular or a reflection (determinant " + std::to_string(det) + ")");
    s = std::cbrt(det);
    R = A / s;
    // Files print matrices to about six digits: accept that much rounding,
    // and use the nearest rotation for the frames.
    if((R.transpose() * R - Eigen::Matrix3d::Identity()).norm() > 1e-4)
      throw Invalid_input("transform: the matrix is not a rotation times a uniform scale");
    R = polar_decomposition(R).R;
  }

  Condition_data& editable(Condition c, const char* what)
  {
    Condition_data& d = at(c);
    if(d.kind != Condition_kind::Editable)
      throw Invalid_input(std::string(what) + ": condition " + std::to_string(c) + " is fixed");
    return d;
  }

  bool adjacent(int a, int b) const
  {
    const Flat_lists::Range r = domain_.rings[std::size_t(a)];
    return std::binary_search(r.begin(), r.end(), b);
  }

  void check_shape(const Condition_data& d) const
  {
    const std::vector<int>& V = d.vertices;
    if(V.empty()) throw Invalid_input("condition: no vertex given");
    auto name = [](int v) { return std::to_string(v); };
    switch(d.shape)
    {
    case Condition_shape::Vertex:
      if(V.size() != 1) throw Invalid_input("condition: a vertex condition has one vertex, got " + std::to_string(V.size()));
      break;
    case Condition_shape::Open_curve:
    case Condition_shape::Closed_curve:
    {
      const bool closed = d.shape == Condition_shape::Closed_curve;
      if(V.size() < (closed ? 3u : 2u))
        throw Invalid_input(std::string("condition: a") + (closed ? " closed curve needs 3" : "n open curve needs 2") +
                            " vertices, got " + std::to_string(V.size()));
      for(std::size_t k = 0; k + 1 < V.size(); ++k)
        if(!adjacent(V[k], V[k + 1]))
          throw Invalid_input("condition: curve vertices " + name(V[k]) + " and " + name(V[k + 1]) +
                              " do not share an edge");
      if(closed && !adjacent(V.back(), V.front()))
        throw Invalid_input("condition: the closed curve's last vertex " + name(V.back()) + " and first vertex " +
                            name(V.front()) + " do not share an edge");
      break;
    }
    case Condition_shape::Region:
    {
      std::vector<bool> in(domain_.size(), false);
      for(int v : V) in[std::size_t(v)] = true;
      const Components c = flagged_vertex_components(domain_.faces, in);
      for(int v : V)
        if(c.label[std::size_t(v)] != c.label[std::size_t(V.front())])
          throw Invalid_input("condition: region vertex " + name(v) + " is not connected to vertex " +
                              name(V.front()) + " through the region's edges");
      break;
    }
    }
  }

  // Frames [normal, tangent, binormal] of the original mesh; the tangent
  // follows a curve, elsewhere the direction to the first ring neighbour.
  void build_frames(Condition_data& d) const
  {
    const std::size_t m = d.vertices.size();
    const bool curve = d.shape == Condition_shape::Open_curve || d.shape == Condition_shape::Closed_curve;
    const bool closed = d.shape == Condition_shape::Closed_curve;
    d.F0.resize(m);
    d.arc.assign(m, 0.0);
    double length = 0.0;
    const std::vector<Eigen::Vector3d> normals = domain_.vertex_normals(d.vertices);
    for(std::size_t k = 0; k < m; ++k)
    {
      const Eigen::Vector3d& nrm = normals[k];
      Eigen::Vector3d dir;
      if(curve)
      {
        const std::size_t prev = k > 0 ? k - 1 : (closed ? m - 1 : k);
        const std::size_t next = k + 1 < m ? k + 1 : (closed ? 0 : k);
        dir = d.P0[next] - d.P0[prev];
        if(k > 0) length += (d.P0[k] - d.P0[k - 1]).norm();
        d.arc[k] = length;
      }
      else
        dir = domain_.X0.row(domain_.rings[std::size_t(d.vertices[k])].front()).transpose() - d.P0[k];
      d.F0[k] = orthonormal_frame(nrm, dir);
    }
    if(curve)
    {
      const double total = length + (closed ? (d.P0.front() - d.P0.back()).norm() : 0.0);
      if(total > 0.0) for(double& u : d.arc) u /= total;
    }
  }

  const Deformation_domain& domain_;
  std::vector<Condition_data> conditions_;
  std::vector<int> owner_, slot_;
};

} // namespace internal
} // namespace Poisson_mesh_editing

#endif // PME_INTERNAL_DEFORMATION_CONDITION_SET_H
