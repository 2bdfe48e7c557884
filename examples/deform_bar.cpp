// Deformation by generalized boundary conditions: first the one-call
// function (twist a bar by turning its top), then an interactive session
// with the class, which factors once and answers every edit with one
// back-substitution: a bend, a scale, a rotation of the normals of a curve
// about their tangents, a vertex moved on its own, naive Poisson editing
// for comparison, and a handle shifted sideways with and without the
// rigidity refinement; last, multiresolution editing of a 90,601-vertex
// bumpy plane (edits on a pyramid's 3,000-vertex coarsest level, details
// added back) against one full-resolution solve.
//
//   deform_bar
// Uses a generated square bar 1 x 1 x 8 (2,082 vertices) and writes
// twisted.off, bent.off, bent_scaled.off, normals_turned.off, vertex_moved.off,
// bent_naive.off, shifted.off, shifted_paper.off and plane_multires.off.
#include <Poisson_mesh_editing/Poisson_deformation.h>
#include <Poisson_mesh_editing/shape_generators.h>
#include <Poisson_mesh_editing/shape_measures.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/OFF.h>

#include <chrono>
#include <cmath>
#include <iostream>
#include <vector>

namespace PME = Poisson_mesh_editing;
using Mesh = CGAL::Surface_mesh<CGAL::Exact_predicates_inexact_constructions_kernel::Point_3>;
using Vertex = Mesh::Vertex_index;

int main()
{
  const int n_side = 8, n_along = 64, ring = 4 * n_side;
  const double length = 8.0;
  Mesh bar;
  PME::soup_to_mesh(PME::make_square_bar(n_side, n_along, 1.0, length), bar);
  // make_square_bar's layout: ring r holds vertices r * ring .. r * ring + ring - 1,
  // then the bottom and the top centre.
  std::vector<Vertex> bottom, top, middle_ring;
  for(int k = 0; k < ring; ++k)
  {
    bottom.push_back(Vertex(k));
    top.push_back(Vertex(n_along * ring + k));
    middle_ring.push_back(Vertex(n_along / 2 * ring + k));
  }
  bottom.push_back(Vertex((n_along + 1) * ring));
  top.push_back(Vertex((n_along + 1) * ring + 1));
  auto write = [](const char* name, const Mesh& m) {
    CGAL::IO::write_OFF(name, m, CGAL::parameters::stream_precision(17));
  };

  try
  {
    // One call: the bottom fixed, the top turned 90 degrees about the bar's axis.
    Mesh twisted = bar;
    Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
    T.topLeftCorner<3, 3>() = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    PME::deform_by_boundary_conditions(twisted, bottom, top, T);
    write("twisted.off", twisted);

    // The class: conditions once, then edits.
    Mesh work = bar;
    PME::Poisson_deformation<Mesh> deformation(work);
    deformation.add_fixed(bottom);
    const auto handle = deformation.add_editable(top);
    deformation.prepare();  // the factorization, before the first edit

    // Bend: turn the top a quarter about the y axis and move it onto the quarter circle.
    const Eigen::Vector3d centre(0, 0, length);
    const double rho = length / (M_PI / 2);
    deformation.rotate(handle, Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()).toRotationMatrix(), centre);
    deformation.translate(handle, Eigen::Vector3d(rho, 0, rho) - centre);
    deformation.write();
    write("bent.off", work);
    const PME::Point_matrix X0 = deformation.original_points();
    std::cout << "bend: mean distortion " << PME::deformation_distortion(X0, deformation.compute(), deformation.triangles()).mean
              << ", volume ratio "
              << PME::enclosed_volume(deformation.compute(), deformation.triangles()) /
                   PME::enclosed_volume(X0, deformation.triangles())
              << ", factorizations " << deformation.report().factorizations << "\n";

    // Scale the bent top by 1.5 about its new centre: the bar thickens toward it.
    deformation.scale(handle, 1.5, Eigen::Vector3d(rho, 0, rho));
    deformation.write();
    write("bent_scaled.off", work);

    // A closed curve in the middle: turn its normals about their tangents by
    // 0.4 radians (a cosine profile along the curve) while the ends stay.
    deformation.reset(handle);
    PME::Propagation_settings gaussian;
    gaussian.weighting = PME::Weighting_scheme::Gaussian;
    gaussian.strength = PME::Strength_field::Cosine;
    gaussian.influence_radius = 2.0;
    const auto belt = deformation.add_editable(middle_ring, PME::Condition_shape::Closed_curve, gaussian);
    deformation.rotate_normals_about_tangents(belt, 0.4, [](double u) { return std::cos(2 * M_PI * u); });
    deformation.write();  // the constrained set changed: this one refactors
    write("normals_turned.off", work);

    // One vertex of the belt pulled outward on its own; its frame change is
    // read from an intermediate solve.
    deformation.reset(belt);
    const Vertex v = middle_ring.front();
    deformation.move_vertex(belt, v, Eigen::Vector3d(X0.row(Eigen::Index(v))) + Eigen::Vector3d(0.4, 0, 0));
    deformation.write();
    write("vertex_moved.off", work);
    std::cout << "moved vertex: " << deformation.report().solves << " solves, factorizations "
              << deformation.report().factorizations << "\n";

    // Naive Poisson editing of the same bend: original gradients.
    Mesh naive_mesh = bar;
    PME::Deformation_settings naive;
    naive.mode = PME::Editing_mode::Naive;
    PME::Poisson_deformation<Mesh> baseline(naive_mesh, PME::parameters::deformation_settings(naive));
    baseline.add_fixed(bottom);
    const auto h = baseline.add_editable(top);
    baseline.rotate(h, Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()).toRotationMatrix(), centre);
    baseline.translate(h, Eigen::Vector3d(rho, 0, rho) - centre);
    baseline.write();
    write("bent_naive.off", naive_mesh);
    std::cout << "naive bend: mean distortion "
              << PME::deformation_distortion(X0, baseline.compute(), baseline.triangles()).mean << "\n";

    // A handle moved, not turned: the top shifted sideways. The paper's
    // propagation has no rotation to spread (its result is naive editing's
    // shear); the rigidity refinement (on by default) turns the faces.
    for(int refine = 0; refine < 2; ++refine)
    {
      Mesh shifted = bar;
      PME::Deformation_settings s;
      if(!refine) s.refinement.max_iterations = 0; // the paper's method
      PME::Poisson_deformation<Mesh> d(shifted, PME::parameters::deformation_settings(s));
      d.add_fixed(bottom);
      d.translate(d.add_editable(top), Eigen::Vector3d(2.0, 0, 0));
      const PME::Deformation_report& r = d.write();
      write(refine ? "shifted.off" : "shifted_paper.off", shifted);
      std::cout << (refine ? "shift, refined: " : "shift, paper's method: ") << "mean distortion "
                << PME::deformation_distortion(X0, d.compute(), d.triangles()).mean << ", "
                << r.refinement_iterations << " refinement iterations, rigidity energy " << r.initial_energy
                << " -> " << r.energy << ", " << r.folded_faces << " folded faces\n";
    }

    // Multiresolution: a bumpy plane, its border fixed, a disc lifted and
    // turned, edited three times on the pyramid's coarsest level.
    Mesh plane;
    PME::soup_to_mesh(PME::make_height_field(300, 1.0, [](double x, double y) {
                        return 0.05 * std::sin(2.2 * x) * std::cos(1.7 * y) + 0.01 * std::sin(50 * x) * std::sin(50 * y);
                      }),
                      plane);
    PME::Deformation_settings ms;
    ms.multiresolution.enabled = true;
    ms.multiresolution.coarse_vertices = 3000;
    PME::Poisson_deformation<Mesh> md(plane, PME::parameters::deformation_settings(ms));
    std::vector<Vertex> edge, disc;
    for(Vertex v : plane.vertices())
    {
      const auto& p = plane.point(v);
      if(std::max(std::abs(p.x()), std::abs(p.y())) > 1.0 - 1e-9) edge.push_back(v);
      else if(p.x() * p.x() + p.y() * p.y() < 0.15 * 0.15) disc.push_back(v);
    }
    md.add_fixed(edge);
    const auto lift = md.add_editable(disc);
    md.prepare(); // the pyramid and the coarse factorization
    for(int e = 1; e <= 3; ++e)
    {
      md.reset(lift);
      md.translate(lift, Eigen::Vector3d(0, 0, 0.1 * e));
      md.rotate(lift, Eigen::AngleAxisd(0.15 * e, Eigen::Vector3d::UnitX()).toRotationMatrix(),
                Eigen::Vector3d(0, 0, 0.1 * e));
      const auto t0 = std::chrono::steady_clock::now();
      const PME::Deformation_report& r = md.write();
      std::cout << "multiresolution edit " << e << ": solved on " << r.solve_vertices << " of "
                << num_vertices(plane) << " vertices in "
                << std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() << " s\n";
    }
    write("plane_multires.off", plane);
    const PME::Point_matrix multi = md.compute(), full = md.compute_full_resolution(); // the final full solve
    std::cout << "multiresolution vs full resolution: mean distance "
              << (multi - full).rowwise().norm().mean() / (2.0 * std::sqrt(2.0)) << " of the diagonal\n";
  }
  catch(const PME::Error& e)
  {
    std::cerr << "deform_bar: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
