// The CGAL Lab plugin's headless check, outside the application: two hidden
// test cases of the test program, run by test/tools/test_cgal_lab.sh around
// the CGAL Lab session (not by ctest's per-file entries), on the folder named
// by PME_CGAL_LAB_CHECK_DIR:
//
//   pme_tests "[.cgal_lab_inputs]"    writes the generated input meshes and
//                                     DIR/inputs.js (the selections, as vertex
//                                     and face index arrays, for
//                                     cgal_lab/check/session.js)
//   pme_tests "[.cgal_lab_compare]"   runs the library's one-call functions on
//                                     the same inputs with the session's
//                                     settings, and compares with what the
//                                     plugin saved in DIR: every result must
//                                     agree to 1e-9 of the bounding-box
//                                     diagonal.
//
// In the test program rather than a program of its own: the four
// algorithms' templates are instantiated there already, and a separate
// program compiled them again (doc/layout.md).
// Keep the settings here and in session.js the same.
#include <Poisson_mesh_editing/Poisson_deformation.h>
#include <Poisson_mesh_editing/Poisson_shape_interpolator.h>
#include <Poisson_mesh_editing/Normal_driven_filter.h>
#include <Poisson_mesh_editing/Poisson_merger.h>
#include <Poisson_mesh_editing/shape_generators.h>
#include <Poisson_mesh_editing/shape_measures.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/OFF.h>

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

// In its own namespace: the tests are compiled as unity batches (test/CMakeLists.txt).
namespace pme_test_cgal_lab_check {

namespace PME = Poisson_mesh_editing;
using Mesh = CGAL::Surface_mesh<CGAL::Exact_predicates_inexact_constructions_kernel::Point_3>;
using Vertex = Mesh::Vertex_index;
using Face = Mesh::Face_index;

namespace {

constexpr double kLength = 4.0;

// The session's inputs, generated the same way each time.
Mesh tube_source()
{
  Mesh m;
  PME::soup_to_mesh(PME::make_capped_tube(32, 60, 0.3, kLength), m);
  return m;
}
Mesh tube_target()
{
  Mesh m;
  PME::soup_to_mesh(PME::bent_copy(PME::make_capped_tube(32, 60, 0.3, kLength), M_PI, kLength), m);
  return m;
}
Mesh noisy_cube()
{
  Mesh m;
  PME::soup_to_mesh(PME::with_gaussian_noise(PME::make_cube(20), 0.3 / 20.0, 42), m);
  return m;
}
Mesh hemisphere(bool upper)
{
  PME::Triangle_soup s = PME::select_faces(PME::make_uv_sphere(32, 48), [upper](const Eigen::Vector3d& c) {
    return upper ? c.z() > 0.0 : c.z() < 0.0;
  });
  if(!upper)
    for(Eigen::Vector3d& p : s.points) p *= 1.5;
  Mesh m;
  PME::soup_to_mesh(s, m);
  return m;
}
// 100,800 vertices: the drag timing.
Mesh big_tube()
{
  Mesh m;
  PME::soup_to_mesh(PME::make_capped_tube(160, 629, 0.3, kLength), m);
  return m;
}

template <class Pred>
std::vector<Vertex> vertices_where(const Mesh& m, Pred p)
{
  std::vector<Vertex> r;
  for(Vertex v : vertices(m))
    if(p(m.point(v))) r.push_back(v);
  return r;
}
std::vector<Vertex> bottom(const Mesh& m) { return vertices_where(m, [](const auto& p) { return p.z() < 0.4; }); }
std::vector<Vertex> top(const Mesh& m) { return vertices_where(m, [](const auto& p) { return p.z() > kLength - 0.4; }); }
std::vector<Vertex> region(const Mesh& m) { return vertices_where(m, [](const auto& p) { return p.z() > 0.75 * kLength; }); }
std::vector<Face> left_faces(const Mesh& m)
{
  std::vector<Face> r;
  for(Face f : faces(m))
  {
    double x = 0.0;
    for(Vertex v : vertices_around_face(halfedge(f, m), m)) x += m.point(v).x() / 3.0;
    if(x < 0.0) r.push_back(f);
  }
  return r;
}

// The equator vertex (a border vertex of both hemispheres) nearest to the
// angle `degrees` about z.
Vertex equator_vertex(const Mesh& m, double degrees)
{
  Vertex best;
  double d = std::numeric_limits<double>::infinity();
  for(Vertex v : vertices(m))
  {
    const auto& p = m.point(v);
    if(!is_border(v, m)) continue;
    const double e = std::abs(std::remainder(std::atan2(p.y(), p.x()) - degrees * M_PI / 180.0, 2.0 * M_PI));
    if(e < d)
    {
      d = e;
      best = v;
    }
  }
  return best;
}
// The key pairs of the session's second merge: the part's border at 0, 90,
// 180 and 270 degrees with the base's 30 degrees further (a twist that arc
// length would not give).
std::vector<std::pair<std::size_t, std::size_t>> key_pairs(const Mesh& part, const Mesh& base)
{
  std::vector<std::pair<std::size_t, std::size_t>> pairs;
  for(double a : {0.0, 90.0, 180.0, 270.0})
    pairs.emplace_back(std::size_t(equator_vertex(part, a)), std::size_t(equator_vertex(base, a + 30.0)));
  return pairs;
}

template <class Range>
std::string js_array(const Range& r)
{
  std::ostringstream s;
  s << "[";
  bool first = true;
  for(auto x : r)
  {
    s << (first ? "" : ",") << std::size_t(x);
    first = false;
  }
  s << "]";
  return s.str();
}

void write(const std::string& path, const Mesh& m)
{
  if(!CGAL::IO::write_OFF(path, m, CGAL::parameters::stream_precision(17)))
    throw std::runtime_error("cannot write " + path);
}

Mesh read(const std::string& path)
{
  Mesh m;
  if(!CGAL::IO::read_OFF(path, m)) throw std::runtime_error("cannot read " + path + " (did the session save it?)");
  return m;
}

// A handle motion of the session: `degrees` about y through the handle's
// centroid c, then moved by t: x -> c + t + R (x - c).
Eigen::Matrix4d handle_motion(const Mesh& m, const std::vector<Vertex>& handle, double degrees, const Eigen::Vector3d& t)
{
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for(Vertex v : handle) c += Eigen::Vector3d(m.point(v).x(), m.point(v).y(), m.point(v).z());
  c /= double(handle.size());
  const Eigen::Matrix3d R = Eigen::AngleAxisd(degrees * M_PI / 180.0, Eigen::Vector3d::UnitY()).toRotationMatrix();
  Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
  T.topLeftCorner<3, 3>() = R;
  T.topRightCorner<3, 1>() = c + t - R * c;
  return T;
}

// The plugin's settings for a drag on a coarse level of `level` vertices
// (multiresolution editing, no refinement) or for the release (the whole
// mesh, refined): as deformation_settings() and update_deformation() in
// the plugin.
PME::Deformation_settings drag_settings(std::size_t level)
{
  PME::Deformation_settings s;
  s.refinement.max_iterations = 0;
  s.multiresolution.enabled = true;
  s.multiresolution.coarse_vertices = level;
  return s;
}

// The session's coarse levels: 400 vertices for the 1,954-vertex tube, the
// plugin's default (10,000) for the 100K tube.
constexpr std::size_t small_drag_level = 400, big_drag_level = 10000;

// One result of the session against the one-call function's: same size,
// and every vertex within 1e-9 of the bounding-box diagonal.
void compare(const std::string& what, const Mesh& expected, const std::string& path)
{
  INFO(what << " (" << path << ")");
  const Mesh got = read(path);
  REQUIRE(num_vertices(got) == num_vertices(expected));
  REQUIRE(num_faces(got) == num_faces(expected));
  const PME::Point_matrix E = PME::read_indexed_mesh(expected).points, G = PME::read_indexed_mesh(got).points;
  const double d = PME::max_vertex_distance(E, G) / PME::bounding_box_diagonal(E);
  std::cout << what << ": largest distance " << d << " of the diagonal\n";
  CHECK(d <= 1e-9);
}

// The folder of the session, from PME_CGAL_LAB_CHECK_DIR.
std::string check_dir()
{
  const char* d = std::getenv("PME_CGAL_LAB_CHECK_DIR");
  if(d == nullptr || *d == '\0') throw std::runtime_error("PME_CGAL_LAB_CHECK_DIR is not set");
  return d;
}

} // namespace

TEST_CASE("CGAL Lab check: the session's inputs", "[.cgal_lab_inputs]")
{
  const std::string folder = check_dir(), dir = folder + "/";
  const Mesh source = tube_source(), target = tube_target(), noisy = noisy_cube();
  const Mesh part = hemisphere(true), base = hemisphere(false), big = big_tube();
  write(dir + "source.off", source);
  write(dir + "target.off", target);
  write(dir + "noisy.off", noisy);
  write(dir + "part.off", part);
  write(dir + "base.off", base);
  write(dir + "big.off", big);
  std::ofstream js(dir + "inputs.js");
  js << "var input_dir = \"" << folder << "\";\n"
     << "var region = " << js_array(region(source)) << ";\n"
     << "var fixed = " << js_array(bottom(source)) << ";\n"
     << "var handle = " << js_array(top(source)) << ";\n"
     << "var left_faces = " << js_array(left_faces(noisy)) << ";\n"
     << "var big_fixed = " << js_array(bottom(big)) << ";\n"
     << "var big_handle = " << js_array(top(big)) << ";\n";
  // The key pairs' vertices in no particular order: the part's reversed,
  // the base's rotated by one.
  std::vector<std::size_t> pk, bk;
  for(const auto& p : key_pairs(part, base))
  {
    pk.insert(pk.begin(), p.first);
    bk.push_back(p.second);
  }
  std::rotate(bk.begin(), bk.begin() + 1, bk.end());
  js << "var part_keys = " << js_array(pk) << ";\n"
     << "var base_keys = " << js_array(bk) << ";\n"
     << "var part_interior = " << std::size_t(*std::find_if(vertices(part).begin(), vertices(part).end(), [&](Vertex v) {
          return !is_border(v, part);
        })) << ";\n";
  js.close();
  REQUIRE(js);
  std::cout << "inputs written; the big tube has " << num_vertices(big) << " vertices\n";
}

TEST_CASE("CGAL Lab check: the session's results against the one-call functions", "[.cgal_lab_compare]")
{
  const std::string dir = check_dir() + "/";
  const Mesh source = tube_source(), target = tube_target(), noisy = noisy_cube();
  const Mesh part = hemisphere(true), base = hemisphere(false);

  // Interpolation: the one-call function at t = 0.5; frames 0 and 5 of 11;
  // the local morph (the class with region_transition) at t = 1.
  Mesh middle = source;
  PME::interpolate_shapes(source, target, 0.5, middle);
  compare("interpolation t = 0.5", middle, dir + "interpolation.off");
  compare("exported frame 0 (t = 0)", source, dir + "frames/frame_000.off");
  compare("exported frame 5 (t = 0.5)", middle, dir + "frames/frame_005.off");
  compare("exported frame 10 (t = 1)", target, dir + "frames/frame_010.off");
  {
    PME::Poisson_shape_interpolator<Mesh> psi(source, target);
    psi.set_transition_function(
      PME::region_transition(source, region(source), 0.1 * PME::bounding_box_diagonal(PME::read_indexed_mesh(source).points)));
    Mesh local = source;
    psi.write(1.0, local);
    compare("local morph t = 1", local, dir + "local.off");
  }

  // Deformation: the drag (on a coarse level, no refinement) and its
  // release (the whole mesh, refined); the last drag of the 100K tube.
  const Eigen::Matrix4d T = handle_motion(source, top(source), 60.0, Eigen::Vector3d(1.0, 0.0, -0.5));
  for(int refined = 0; refined < 2; ++refined)
  {
    Mesh deformed = source;
    const PME::Deformation_settings s = refined ? PME::Deformation_settings() : drag_settings(small_drag_level);
    const PME::Deformation_report r = PME::deform_by_boundary_conditions(
      deformed, bottom(source), top(source), T, PME::parameters::deformation_settings(s));
    INFO("deformation " << (refined ? "at the release" : "while dragging") << ": the level it solved on");
    CHECK(r.level == (refined ? PME::Solve_level::Full_resolution : PME::Solve_level::Coarse_level));
    compare(refined ? "deformation, at the release (refined)" : "deformation, while dragging (coarse level)",
            deformed, dir + (refined ? "deformed.off" : "deformed_drag.off"));
  }
  {
    // The mouse drags: the handle's final motion, read from the session.
    std::ifstream in(dir + "mouse_motion.txt");
    Eigen::Matrix4d M;
    for(int i = 0; i < 16; ++i) in >> M(i / 4, i % 4);
    INFO("reading " << dir << "mouse_motion.txt");
    REQUIRE(in);
    const double from_script = (M - T).norm();
    std::cout << "mouse drags: the handle's motion differs from the scripted one by " << from_script << "\n";
    INFO("the mouse must have moved the handle away from the scripted motion");
    CHECK(from_script > 1e-3);
    Mesh deformed = source;
    PME::deform_by_boundary_conditions(deformed, bottom(source), top(source), M);
    compare("deformation by mouse drags, after the release (refined)", deformed, dir + "deformed_mouse.off");
  }
  {
    Mesh big = big_tube();
    const std::vector<Vertex> handle = top(big);
    PME::deform_by_boundary_conditions(big, bottom(big), handle,
                                       handle_motion(big, handle, 60.0, Eigen::Vector3d(1.0, 0.0, 0.0)),
                                       PME::parameters::deformation_settings(drag_settings(big_drag_level)));
    compare("100K tube, the last drag (coarse level)", big, dir + "big_drag.off");
  }

  // Filtering: denoising the whole cube, smoothing its left half.
  const auto np = PME::parameters::sigma_g(25.0 * M_PI / 180.0,
                                           PME::parameters::sigma_f(1.5, CGAL::parameters::number_of_iterations(8)));
  Mesh denoised = noisy;
  PME::denoise_by_normals(denoised, np);
  compare("denoising", denoised, dir + "denoised.off");
  Mesh smoothed = noisy;
  PME::smooth_by_normals(left_faces(noisy), smoothed, np);
  compare("smoothing of the selected faces", smoothed, dir + "smoothed.off");

  // Merging the two hemispheres by arc length.
  Mesh merged;
  PME::merge_at_boundaries(part, base, merged);
  compare("merging", merged, dir + "merged.off");
  PME::Merge_settings keyed;
  keyed.correspondence = PME::Seam_correspondence::Key_pairs;
  keyed.key_pairs = key_pairs(part, base);
  Mesh merged_keys;
  PME::merge_at_boundaries(part, base, merged_keys, PME::parameters::merge_settings(keyed));
  compare("merging by key pairs", merged_keys, dir + "merged_keys.off");
}

} // namespace pme_test_cgal_lab_check
