// Properties of the rotation tools: each could fail if the tool were wrong.
#include <Poisson_mesh_editing/internal/base/small_symmetric_eigen.h>
#include <Poisson_mesh_editing/rotation_tools.h>

#include <Eigen/Eigenvalues>

#include <catch2/catch.hpp>

#include <algorithm>
#include <random>

// In its own namespace: the tests are compiled as unity batches (test/CMakeLists.txt).
namespace pme_test_rotation_tools {

namespace PME = Poisson_mesh_editing;
using Eigen::Matrix3d;
using Eigen::Quaterniond;
using Eigen::Vector3d;

namespace {

Matrix3d random_matrix(std::mt19937& rng)
{
  std::normal_distribution<double> g(0.0, 1.0);
  Matrix3d M;
  for(int i = 0; i < 9; ++i) M(i / 3, i % 3) = g(rng);
  return M;
}

Quaterniond random_quaternion(std::mt19937& rng)
{
  std::normal_distribution<double> g(0.0, 1.0);
  Quaterniond q(g(rng), g(rng), g(rng), g(rng));
  return q.normalized();
}

double rotation_distance(const Matrix3d& A, const Matrix3d& B) { return (A - B).norm(); }

} // namespace

TEST_CASE("face frame and deformation gradient map source edges and normal onto the target")
{
  std::mt19937 rng(7);
  for(int trial = 0; trial < 50; ++trial)
  {
    const Matrix3d P = random_matrix(rng), Q = random_matrix(rng);
    const Vector3d p0 = P.col(0), p1 = P.col(1), p2 = P.col(2);
    const Vector3d q0 = Q.col(0), q1 = Q.col(1), q2 = Q.col(2);
    Matrix3d H;
    REQUIRE(PME::deformation_gradient(p0, p1, p2, q0, q1, q2, H));
    CHECK((H * (p1 - p0) - (q1 - q0)).norm() < 1e-9);
    CHECK((H * (p2 - p0) - (q2 - q0)).norm() < 1e-9);
    const Matrix3d F0 = PME::face_frame(p0, p1, p2), F1 = PME::face_frame(q0, q1, q2);
    CHECK((H * F0.col(2) - F1.col(2)).norm() < 1e-9);
    CHECK(std::abs(F1.col(2).norm() - 1.0) < 1e-12);
  }
  Matrix3d H = Matrix3d::Constant(5.0);
  const Vector3d a(0, 0, 0), b(1, 0, 0), c(2, 0, 0); // collinear: degenerate source
  CHECK_FALSE(PME::deformation_gradient(a, b, c, a, b, Vector3d(0, 1, 0), H));
  CHECK(H(0, 0) == 5.0);
}

TEST_CASE("polar decomposition gives a proper rotation and a symmetric factor")
{
  std::mt19937 rng(11);
  int reflections = 0;
  for(int trial = 0; trial < 200; ++trial)
  {
    const Matrix3d H = random_matrix(rng);
    const PME::Polar_decomposition pd = PME::polar_decomposition(H);
    CHECK((pd.R * pd.R.transpose() - Matrix3d::Identity()).norm() < 1e-10);
    CHECK(std::abs(pd.R.determinant() - 1.0) < 1e-10);
    CHECK((pd.S - pd.S.transpose()).norm() < 1e-10);
    CHECK((pd.R * pd.S - H).norm() < 1e-10 * (1.0 + H.norm()));
    CHECK(pd.reflection == (H.determinant() < 0.0));
    if(!pd.reflection)
    {
      Eigen::SelfAdjointEigenSolver<Matrix3d> es(pd.S);
      CHECK(es.eigenvalues().minCoeff() >= -1e-12);
    }
    reflections += pd.reflection ? 1 : 0;
  }
  CHECK(reflections > 50); // both cases were exercised
  // A known case: rotation by 30 degrees about z times a stretch.
  const Matrix3d R = Eigen::AngleAxisd(M_PI / 6, Vector3d::UnitZ()).toRotationMatrix();
  const Matrix3d S = Vector3d(2.0, 0.5, 1.0).asDiagonal();
  const PME::Polar_decomposition pd = PME::polar_decomposition(R * S);
  CHECK(rotation_distance(pd.R, R) < 1e-12);
  CHECK((pd.S - S).norm() < 1e-12);
}

TEST_CASE("nearest rotation: the polar factor, from far in many steps and from near in few")
{
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0.5, 2.0);
  for(int trial = 0; trial < 50; ++trial)
  {
    // A rotation times a symmetric positive definite stretch: det > 0.
    const Matrix3d R = random_quaternion(rng).toRotationMatrix();
    const Matrix3d Q = random_quaternion(rng).toRotationMatrix();
    const Vector3d sigma(u(rng), u(rng), u(rng));
    const Matrix3d H = R * Q * sigma.asDiagonal() * Q.transpose();
    Quaterniond q = Quaterniond::Identity();
    PME::nearest_rotation(H, q, 200);
    CHECK(rotation_distance(q.toRotationMatrix(), PME::polar_decomposition(H).R) < 1e-7);
    // From a start 0.05 rad away, a few steps suffice.
    Quaterniond near = Quaterniond(Eigen::AngleAxisd(0.05, Vector3d::UnitX())) * Quaterniond(R);
    const int steps = PME::nearest_rotation(H, near);
    CHECK(steps <= 12);
    CHECK(rotation_distance(near.toRotationMatrix(), R) < 1e-7);
  }
  // A rotation is its own nearest rotation: no step.
  const Quaterniond r = random_quaternion(rng);
  Quaterniond q = r;
  CHECK(PME::nearest_rotation(r.toRotationMatrix(), q) == 0);
}

TEST_CASE("nearest face rotation: the polar factor of the face's deformation gradient, in closed form")
{
  std::mt19937 rng(11);
  std::normal_distribution<double> g(0.0, 1.0);
  auto point = [&] { return Vector3d(g(rng), g(rng), g(rng)); };
  for(int trial = 0; trial < 100; ++trial)
  {
    const Vector3d p0 = point(), p1 = point(), p2 = point(), q0 = point(), q1 = point(), q2 = point();
    Matrix3d H;
    REQUIRE(PME::deformation_gradient(p0, p1, p2, q0, q1, q2, H));
    const Vector3d n0 = (p1 - p0).cross(p2 - p0).normalized(), n1 = (q1 - q0).cross(q2 - q0).normalized();
    const Matrix3d J = H - n1 * n0.transpose();  // the tangential part: J n0 = 0
    CHECK((J * n0).norm() < 1e-9 * (1.0 + J.norm()));
    double alignment = 0.0;
    const Matrix3d R = PME::nearest_face_rotation(J, n0, n1, &alignment);
    CHECK(rotation_distance(R, PME::polar_decomposition(H).R) < 1e-9);
    CHECK((R * n0 - n1).norm() < 1e-12);
    CHECK(alignment == Approx((R.transpose() * J).trace()).margin(1e-12));
  }
}

TEST_CASE("folded faces: neighbours turned apart by more than 90 degrees, as quaternions or matrices")
{
  const std::vector<std::vector<int>> chain = {{1}, {0, 2}, {1}};  // three faces in a row
  const Quaterniond a = Quaterniond::Identity(), b(Eigen::AngleAxisd(1.4, Vector3d::UnitX()));
  const Quaterniond c(Eigen::AngleAxisd(1.7, Vector3d::UnitX()));  // 97 degrees from a
  CHECK(PME::count_folded_faces(std::vector<Quaterniond>{a, b, b}, chain) == 0);
  CHECK(PME::count_folded_faces(std::vector<Quaterniond>{a, c, c}, chain) == 2);
  CHECK(PME::count_folded_faces(std::vector<Matrix3d>{a.toRotationMatrix(), c.toRotationMatrix(), a.toRotationMatrix()},
                                chain) == 3);
  CHECK(PME::count_folded_faces(std::vector<Matrix3d>{a.toRotationMatrix(), b.toRotationMatrix(), a.toRotationMatrix()},
                                chain) == 0);
}

TEST_CASE("rotation power follows the axis and scales the angle")
{
  std::mt19937 rng(3);
  for(int trial = 0; trial < 50; ++trial)
  {
    const Matrix3d R = random_quaternion(rng).toRotationMatrix();
    CHECK(rotation_distance(PME::rotation_power(R, 0.0), Matrix3d::Identity()) < 1e-12);
    CHECK(rotation_distance(PME::rotation_power(R, 1.0), R) < 1e-9);
    const Matrix3d half = PME::rotation_power(R, 0.5);
    CHECK(rotation_distance(half * half, R) < 1e-9);
    const Vector3d v = PME::rotation_vector(R);
    CHECK(v.norm() <= M_PI + 1e-12);
    CHECK(rotation_distance(PME::rotation_from_vector(v), R) < 1e-9);
  }
  // Beyond pi: a 270-degree rotation vector, halved, is a 135-degree turn
  // the long way round, not the short -45.
  const Vector3d v270 = Vector3d::UnitZ() * (1.5 * M_PI);
  const Matrix3d h = PME::rotation_power(v270, 0.5);
  CHECK(rotation_distance(h, Eigen::AngleAxisd(0.75 * M_PI, Vector3d::UnitZ()).toRotationMatrix()) < 1e-12);
}

TEST_CASE("closest equivalent rotation vector picks the branch nearest a reference")
{
  const Vector3d short_arc = Vector3d::UnitZ() * (-0.5 * M_PI); // 270 degrees seen the short way
  const Vector3d ref = Vector3d::UnitZ() * (1.4 * M_PI);
  const Vector3d v = PME::closest_equivalent_rotation_vector(short_arc, ref);
  CHECK((v - Vector3d::UnitZ() * (1.5 * M_PI)).norm() < 1e-12);
  CHECK(rotation_distance(PME::rotation_from_vector(v), PME::rotation_from_vector(short_arc)) < 1e-12);
  // With a reference at the identity the short arc is kept.
  CHECK((PME::closest_equivalent_rotation_vector(short_arc, Vector3d::Zero()) - short_arc).norm() < 1e-12);
  // The identity near a reference of 2 pi about x stays a full turn about x.
  const Vector3d full = PME::closest_equivalent_rotation_vector(Vector3d::Zero(), Vector3d::UnitX() * 6.0);
  CHECK((full - Vector3d::UnitX() * 2.0 * M_PI).norm() < 1e-12);
}

TEST_CASE("slerp reaches both ends and halves the angle")
{
  const Quaterniond q0 = Quaterniond::Identity();
  const Quaterniond q1(Eigen::AngleAxisd(1.2, Vector3d(1, 2, 3).normalized()));
  CHECK(PME::slerp(q0, q1, 0.0).angularDistance(q0) < 1e-12);
  CHECK(PME::slerp(q0, q1, 1.0).angularDistance(q1) < 1e-12);
  CHECK(std::abs(PME::slerp(q0, q1, 0.5).angularDistance(q0) - 0.6) < 1e-12);
}

TEST_CASE("weighted quaternion average is order and sign independent")
{
  std::mt19937 rng(5);
  // Clustered rotations, as in a neighbourhood of a mesh.
  const Quaterniond centre = random_quaternion(rng);
  std::vector<Quaterniond> q;
  std::vector<double> w;
  std::uniform_real_distribution<double> u(0.1, 1.0);
  for(int i = 0; i < 7; ++i)
  {
    const Quaterniond d(Eigen::AngleAxisd(0.3 * u(rng), random_quaternion(rng).vec().normalized()));
    q.push_back(centre * d);
    w.push_back(u(rng));
  }
  const Quaterniond avg = PME::weighted_quaternion_average(q, w);
  std::vector<int> perm{6, 2, 4, 0, 1, 5, 3};
  std::vector<Quaterniond> q2;
  std::vector<double> w2;
  for(int i : perm)
  {
    Quaterniond flipped = q[std::size_t(i)];
    if(i % 2) flipped.coeffs() = -flipped.coeffs(); // same rotation, other sign
    q2.push_back(flipped);
    w2.push_back(w[std::size_t(i)]);
  }
  const Quaterniond avg2 = PME::weighted_quaternion_average(q2, w2);
  CHECK(avg.angularDistance(avg2) < 1e-10);
  CHECK(avg.angularDistance(centre) < 0.3);
  // Two rotations with equal weights: the slerp midpoint.
  const Quaterniond a = Quaterniond::Identity();
  const Quaterniond b(Eigen::AngleAxisd(1.0, Vector3d::UnitY()));
  CHECK(PME::weighted_quaternion_average({a, b}, {1.0, 1.0}).angularDistance(PME::slerp(a, b, 0.5)) < 1e-10);
  // A zero weight removes its rotation.
  CHECK(PME::weighted_quaternion_average({a, b}, {0.0, 2.0}).angularDistance(b) < 1e-10);
  CHECK_THROWS_AS(PME::weighted_quaternion_average({a, b}, {0.0, 0.0}), PME::Invalid_input);
  CHECK_THROWS_AS(PME::weighted_quaternion_average({a, b}, {1.0, -1.0}), PME::Invalid_input);
  CHECK_THROWS_AS(PME::weighted_quaternion_average({a}, {1.0, 1.0}), PME::Invalid_input);
}

TEST_CASE("weighted geometric mean of scales")
{
  CHECK(PME::weighted_geometric_mean({2.0, 8.0}, {1.0, 1.0}) == Approx(4.0).epsilon(1e-14));
  CHECK(PME::weighted_geometric_mean({2.0, 8.0}, {3.0, 0.0}) == Approx(2.0).epsilon(1e-14));
  CHECK(PME::weighted_geometric_mean({1.5}, {0.2}) == Approx(1.5).epsilon(1e-14));
  CHECK_THROWS_AS(PME::weighted_geometric_mean({0.0, 1.0}, {1.0, 1.0}), PME::Invalid_input);
  CHECK_THROWS_AS(PME::weighted_geometric_mean({1.0, 1.0}, {0.0, 0.0}), PME::Invalid_input);
}

TEST_CASE("minimal rotation maps a onto b about a x b, antiparallel included")
{
  std::mt19937 rng(9);
  std::normal_distribution<double> g(0.0, 1.0);
  for(int trial = 0; trial < 100; ++trial)
  {
    const Vector3d a(g(rng), g(rng), g(rng)), b(g(rng), g(rng), g(rng));
    const Matrix3d R = PME::minimal_rotation(a, b);
    CHECK((R * a.normalized() - b.normalized()).norm() < 1e-10);
    CHECK(std::abs(R.determinant() - 1.0) < 1e-10);
    // The axis a x b is fixed, and the angle is the angle between a and b.
    const Vector3d axis = a.cross(b).normalized();
    CHECK((R * axis - axis).norm() < 1e-10);
    CHECK(Eigen::AngleAxisd(R).angle() == Approx(std::acos(a.normalized().dot(b.normalized()))).margin(1e-9));
  }
  for(const Vector3d& a : {Vector3d(1, 0, 0), Vector3d(0, 0, 2), Vector3d(1, 1, 1)})
  {
    const Matrix3d R = PME::minimal_rotation(a, -a);
    CHECK((R * a + a).norm() < 1e-10);
    CHECK(std::abs(R.determinant() - 1.0) < 1e-10);
  }
  CHECK(PME::minimal_rotation(Vector3d(0, 1, 0), Vector3d(0, 3, 0)).isIdentity(1e-14));
  CHECK_THROWS_AS(PME::minimal_rotation(Vector3d::Zero(), Vector3d::UnitX()), PME::Invalid_input);
}

TEST_CASE("small symmetric eigen decomposition: Eigen's eigenvalues, orthonormal vectors, repeated and rank-deficient cases")
{
  std::mt19937 rng(11);
  std::normal_distribution<double> g;
  for(int trial = 0; trial < 300; ++trial)
  {
    const int n = 1 + trial % 8;
    Eigen::MatrixXd B(n, n);
    for(int i = 0; i < n; ++i)
      for(int j = 0; j < n; ++j) B(i, j) = g(rng);
    Eigen::MatrixXd A = B * B.transpose();
    if(trial % 3 == 0) A = Eigen::MatrixXd::Identity(n, n); // every eigenvalue repeated
    if(trial % 5 == 0) A = 1e6 * B.col(0) * B.col(0).transpose(); // rank one
    Eigen::VectorXd d;
    Eigen::MatrixXd V;
    PME::internal::small_symmetric_eigen(A, d, V);
    CHECK((V * d.asDiagonal() * V.transpose() - A).norm() <= 1e-13 * A.norm());
    CHECK((V.transpose() * V - Eigen::MatrixXd::Identity(n, n)).norm() < 1e-13);
    Eigen::VectorXd sorted = d;
    std::sort(sorted.data(), sorted.data() + n);
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> reference(A);
    CHECK((sorted - reference.eigenvalues()).norm() <= 1e-13 * A.norm());
  }
}

TEST_CASE("quaternion average from a moment with a nearly repeated top eigenvalue: the full solver's dominant vector")
{
  // Two rotations of equal weight 180 degrees apart in quaternion space
  // (orthogonal quaternions) plus a slightly heavier third: power iteration
  // converges slowly, and the answer is the third's direction.
  const Eigen::Vector4d a(1, 0, 0, 0), b(0, 1, 0, 0), c = Eigen::Vector4d(0, 0, 1, 1).normalized();
  const Eigen::Matrix4d M = a * a.transpose() + b * b.transpose() + (1.0 + 1e-9) * c * c.transpose();
  Eigen::Quaterniond seed;
  seed.coeffs() = Eigen::Vector4d(1, 1, 0.01, 0).normalized();
  const Eigen::Quaterniond q = PME::quaternion_average_from_moment(M, seed);
  CHECK(std::abs(q.coeffs().dot(c)) == Approx(1.0).margin(1e-6));
  CHECK(q.coeffs().dot(seed.coeffs()) >= 0.0); // the seed's hemisphere
  CHECK(q.coeffs().norm() == Approx(1.0).margin(1e-12));
}

} // namespace pme_test_rotation_tools
