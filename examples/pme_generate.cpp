// pme_generate: the library's shape generators (shape_generators.h) on the
// command line, for scripts (the manual's figures) and quick experiments:
//
//   pme_generate SHAPE ARGS... [--bend ANGLE,LENGTH] [--twist ANGLE,LENGTH]
//                [--rotate AXIS,DEGREES] [--translate X,Y,Z]
//                [--noise SIGMA [--seed S]] -o OUT
//
//   bar N_SIDE N_ALONG WIDTH LENGTH            make_square_bar (closed)
//   tube N_AROUND N_ALONG RADIUS LENGTH        make_capped_tube (closed)
//   open-tube N_AROUND N_ALONG RADIUS Z0 LENGTH CAP   make_open_tube (CAP 1: top capped, 0: both ends open)
//   hemisphere N_LAT N_LON RADIUS upper|lower  make_uv_sphere, the faces above (below) z = 0
//   bumps N HALF_WIDTH AMPLITUDE               make_height_field, z = A sin(2.2 x) cos(1.7 y)
//   sphere N RADIUS                            make_cube_sphere (closed, no poles, 6 N^2 + 2 vertices)
//   mesh IN                                    a mesh file (repaired as the other tools repair it)
//   noise IN SIGMA                             the same as: mesh IN --noise SIGMA
//
// From a mesh file the output keeps the input's polygons and attributes
// (texture coordinates, colours, groups, PLY properties), with only the
// positions changed, as the editing tools write their results; --no-repair
// refuses a file that needs a repair. --ascii / --binary choose PLY or
// STL's encoding (by default binary, or a text input's).
//
// The options apply in that order (angles of --bend and --twist in
// radians, as bent_copy and twisted_copy take them; --rotate in degrees
// about x, y or z). --noise moves every vertex along its normal by
// Gaussian noise of standard deviation SIGMA mean edge lengths (of the
// shape as transformed), seeded by --seed (default 1): with_normal_noise.
// An output ending in .ply is binary PLY. Bad input: one line on stderr,
// exit code 1, no file.
#include "tool_support.h"

#include <Poisson_mesh_editing/shape_generators.h>
#include <Poisson_mesh_editing/shape_measures.h>

#include <Eigen/Geometry>

#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

namespace PME = Poisson_mesh_editing;
using pme_tool::Tool_error;

namespace {

double number(const std::string& s, const std::string& what)
{
  std::size_t used = 0;
  double v = 0.0;
  try { v = std::stod(s, &used); }
  catch(const std::exception&) { used = 0; }
  if(used != s.size() || !std::isfinite(v)) throw Tool_error(what + ": expected a number, got '" + s + "'");
  return v;
}

double positive(const std::string& s, const std::string& what)
{
  const double v = number(s, what);
  if(!(v > 0.0)) throw Tool_error(what + ": expected a positive number, got '" + s + "'");
  return v;
}

int count(const std::string& s, const std::string& what)
{
  const double v = number(s, what);
  if(v != std::floor(v) || v < 1 || v > 1e6) throw Tool_error(what + ": expected a count from 1, got '" + s + "'");
  return int(v);
}

std::vector<double> numbers(const std::string& list, std::size_t n, const std::string& what)
{
  std::vector<double> v;
  std::size_t start = 0;
  while(true)
  {
    const std::size_t comma = list.find(',', start);
    v.push_back(number(list.substr(start, comma - start), what));
    if(comma == std::string::npos) break;
    start = comma + 1;
  }
  if(v.size() != n) throw Tool_error(what + ": expected " + std::to_string(n) + " comma-separated numbers, got '" + list + "'");
  return v;
}

PME::Triangle_soup make_shape(const std::vector<std::string>& a)
{
  const std::string& shape = a[0];
  auto need = [&](std::size_t n) {
    if(a.size() != n + 1)
      throw Tool_error(shape + ": expected " + std::to_string(n) + " arguments, got " + std::to_string(a.size() - 1));
  };
  if(shape == "bar")
  {
    need(4);
    return PME::make_square_bar(count(a[1], "N_SIDE"), count(a[2], "N_ALONG"), positive(a[3], "WIDTH"),
                                positive(a[4], "LENGTH"));
  }
  if(shape == "tube")
  {
    need(4);
    return PME::make_capped_tube(count(a[1], "N_AROUND"), count(a[2], "N_ALONG"), positive(a[3], "RADIUS"),
                                 positive(a[4], "LENGTH"));
  }
  if(shape == "open-tube")
  {
    need(6);
    if(a[6] != "0" && a[6] != "1") throw Tool_error("CAP: expected 0 or 1, got '" + a[6] + "'");
    return PME::make_open_tube(count(a[1], "N_AROUND"), count(a[2], "N_ALONG"), positive(a[3], "RADIUS"),
                               number(a[4], "Z0"), positive(a[5], "LENGTH"), a[6] == "1");
  }
  if(shape == "hemisphere")
  {
    need(4);
    if(a[4] != "upper" && a[4] != "lower") throw Tool_error("expected 'upper' or 'lower', got '" + a[4] + "'");
    const bool upper = a[4] == "upper";
    return PME::select_faces(PME::make_uv_sphere(count(a[1], "N_LAT"), count(a[2], "N_LON"), positive(a[3], "RADIUS")),
                             [upper](const Eigen::Vector3d& c) { return upper ? c.z() > 0.0 : c.z() < 0.0; });
  }
  if(shape == "bumps")
  {
    need(3);
    const double amplitude = number(a[3], "AMPLITUDE");
    return PME::make_height_field(count(a[1], "N"), positive(a[2], "HALF_WIDTH"), [amplitude](double x, double y) {
      return amplitude * std::sin(2.2 * x) * std::cos(1.7 * y);
    });
  }
  if(shape == "sphere")
  {
    need(2);
    return PME::make_cube_sphere(count(a[1], "N"), positive(a[2], "RADIUS"));
  }
  throw Tool_error("unknown shape '" + shape + "' (bar, tube, open-tube, hemisphere, bumps, sphere, mesh, noise)");
}

} // namespace

int main(int argc, char** argv)
{
  return pme_tool::run_tool("pme_generate", [&]() -> int {
    std::vector<std::string> shape;
    std::string out, bend, twist, rotate, translate, noise, seed;
    bool repair = true;
    pme_tool::Write_options write;
    for(int i = 1; i < argc; ++i)
    {
      const std::string arg = argv[i];
      auto value = [&](std::string& into) {
        if(i + 1 >= argc) throw Tool_error(arg + ": missing value");
        into = argv[++i];
      };
      if(arg == "-h" || arg == "--help")
      {
        std::cout << "pme_generate SHAPE ARGS... [--bend ANGLE,LENGTH] [--twist ANGLE,LENGTH] [--rotate AXIS,DEGREES]"
                     " [--translate X,Y,Z] [--noise SIGMA [--seed S]] -o OUT\n  shapes: bar N_SIDE N_ALONG WIDTH LENGTH | tube N_AROUND N_ALONG "
                     "RADIUS LENGTH | open-tube N_AROUND N_ALONG RADIUS Z0 LENGTH CAP | hemisphere N_LAT N_LON RADIUS "
                     "upper|lower | bumps N HALF_WIDTH AMPLITUDE | sphere N RADIUS | mesh IN | noise IN SIGMA\n"
                     "  a mesh file keeps its polygons and attributes; --no-repair refuses one that needs a repair;\n"
                     "  --ascii / --binary: PLY or STL encoding\n";
        return 0;
      }
      if(arg == "-o" || arg == "--output") value(out);
      else if(arg == "--bend") value(bend);
      else if(arg == "--twist") value(twist);
      else if(arg == "--rotate") value(rotate);
      else if(arg == "--translate") value(translate);
      else if(arg == "--noise") value(noise);
      else if(arg == "--seed") value(seed);
      else if(arg == "--no-repair") repair = false;
      else if(arg == "--ascii" || arg == "--binary")
      {
        const int b = arg == "--binary";
        if(write.binary >= 0 && write.binary != b) throw Tool_error("--ascii and --binary cannot both be given");
        write.binary = b;
      }
      else if(arg.size() > 1 && arg[0] == '-' && !std::isdigit(static_cast<unsigned char>(arg[1])))
        throw Tool_error("unknown option " + arg);
      else shape.push_back(arg);
    }
    if(shape.empty()) throw Tool_error("expected a shape (see --help)");
    if(out.empty()) throw Tool_error("expected -o OUT");
    if(!pme_tool::has_mesh_extension(out)) throw Tool_error(out + ": unsupported output type (use .off, .obj, .ply or .stl)");
    // a user's mesh: "mesh IN", or "noise IN SIGMA"
    std::unique_ptr<pme_tool::Input_mesh> input;
    PME::Triangle_soup s;
    if(shape[0] == "mesh" || shape[0] == "noise")
    {
      const std::size_t n = shape[0] == "mesh" ? 1 : 2;
      if(shape.size() != n + 1)
        throw Tool_error(shape[0] + ": expected " + std::string(n == 1 ? "IN" : "IN SIGMA") + ", got " +
                         std::to_string(shape.size() - 1) + " arguments");
      if(n == 2)
      {
        if(!noise.empty()) throw Tool_error("noise IN SIGMA: give the noise once (not also --noise)");
        noise = shape[2];
      }
      input = std::make_unique<pme_tool::Input_mesh>(pme_tool::read_input_mesh(shape[1], "pme_generate", repair));
      const PME::Point_matrix X = pme_tool::points_of(input->mesh);
      for(Eigen::Index i = 0; i < X.rows(); ++i) s.points.push_back(X.row(i).transpose());
      s.triangles = input->prepared.mesh.triangles;
    }
    else
    {
      if(!repair) throw Tool_error("--no-repair: only with a mesh file (mesh IN, noise IN SIGMA)");
      s = make_shape(shape); // the generators' own errors name the parameter
    }
    if(!bend.empty())
    {
      const std::vector<double> v = numbers(bend, 2, "--bend");
      s = PME::bent_copy(s, v[0], v[1]);
    }
    if(!twist.empty())
    {
      const std::vector<double> v = numbers(twist, 2, "--twist");
      s = PME::twisted_copy(s, v[0], v[1]);
    }
    if(!rotate.empty())
    {
      const std::size_t comma = rotate.find(',');
      const std::string axis = rotate.substr(0, comma);
      if(comma == std::string::npos || (axis != "x" && axis != "y" && axis != "z"))
        throw Tool_error("--rotate: expected AXIS,DEGREES with AXIS x, y or z, got '" + rotate + "'");
      const double degrees = number(rotate.substr(comma + 1), "--rotate");
      const Eigen::Vector3d u = axis == "x" ? Eigen::Vector3d::UnitX() : axis == "y" ? Eigen::Vector3d::UnitY()
                                                                                      : Eigen::Vector3d::UnitZ();
      const Eigen::Matrix3d R = Eigen::AngleAxisd(degrees * M_PI / 180.0, u).toRotationMatrix();
      for(Eigen::Vector3d& p : s.points) p = R * p;
    }
    if(!translate.empty())
    {
      const std::vector<double> v = numbers(translate, 3, "--translate");
      for(Eigen::Vector3d& p : s.points) p += Eigen::Vector3d(v[0], v[1], v[2]);
    }
    if(!seed.empty() && noise.empty()) throw Tool_error("--seed: only with --noise");
    if(!noise.empty())
    {
      const double sigma = number(noise, "--noise");
      if(sigma < 0.0) throw Tool_error("--noise: expected a non-negative number, got '" + noise + "'");
      const double value = seed.empty() ? 1.0 : number(seed, "--seed");
      if(value != std::floor(value) || value < 0.0 || value > 4294967295.0)
        throw Tool_error("--seed: expected an integer from 0 to 4294967295, got '" + seed + "'");
      const double edge = PME::mean_edge_length(PME::soup_points(s), s.triangles);
      s = PME::with_normal_noise(s, sigma * edge, unsigned(value));
    }
    pme_tool::Mesh m;
    PME::soup_to_mesh(s, m);
    if(input) pme_tool::write_result(out, *input, m, write, "pme_generate");
    else pme_tool::write_mesh(out, m, write, "pme_generate");
    std::printf("pme_generate: wrote %s (%zu vertices, %zu faces)\n", out.c_str(), s.points.size(), s.triangles.size());
    return 0;
  });
}
