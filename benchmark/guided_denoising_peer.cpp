// The driver of the Guided Denoising code's algorithm classes, headless:
// a DataManager holding the noisy mesh, a ParameterSet filled by the
// algorithm's own initParameters() (its defaults), then denoise(). Built
// only when PME_GUIDED_DENOISING_SOURCE names that code's src/Denoising
// folder (see benchmark/CMakeLists.txt).
#include "guided_denoising_peer.h"

#include "Algorithms/BilateralNormalFilteringForMeshDenoising.h"
#include "Algorithms/GuidedMeshNormalFiltering.h"
#include "Algorithms/MeshDenoisingViaL0Minimization.h"
#include "datamanager.h"
#include "parameterset.h"

#include <cmath>

namespace pme_peer {

namespace {

// The code's L0 takes alpha and lambda from the mean *signed* dihedral
// angle, which cancels on a closed mesh (convex and concave edges) and
// leaves the meshes noisy; the measurements use the mean unsigned angle,
// the same formulas otherwise (alpha 0.1 a, lambda 0.2 e^2 a).
void unsigned_l0_parameters(TriMesh mesh, ParameterSet& set)
{
  mesh.request_face_normals();
  mesh.update_face_normals();
  double angle = 0.0, edges = 0.0, length = 0.0;
  for(TriMesh::EdgeIter e = mesh.edges_begin(); e != mesh.edges_end(); ++e)
  {
    if(!mesh.is_boundary(*e)) angle += std::abs(mesh.calc_dihedral_angle(*e));
    length += mesh.calc_edge_length(*e);
    edges += 1.0;
  }
  angle /= edges;
  length /= edges;
  set.setValue(QString("alpha"), 0.1 * angle);
  set.setValue(QString("lambda"), 0.2 * length * length * angle);
}

} // namespace

std::vector<double> guided_denoising(const std::vector<double>& xyz, const std::vector<int>& triangles,
                                     Guided_denoising_method method)
{
  TriMesh mesh;
  std::vector<TriMesh::VertexHandle> v;
  for(std::size_t i = 0; i + 2 < xyz.size(); i += 3)
    v.push_back(mesh.add_vertex(TriMesh::Point(xyz[i], xyz[i + 1], xyz[i + 2])));
  for(std::size_t f = 0; f + 2 < triangles.size(); f += 3)
    if(!mesh.add_face(v[std::size_t(triangles[f])], v[std::size_t(triangles[f + 1])], v[std::size_t(triangles[f + 2])])
          .is_valid())
      return {};
  DataManager data;
  data.setMesh(mesh);
  data.setNoisyMesh(mesh);
  data.setOriginalMesh(mesh);
  ParameterSet set;
  // (Each class by its own type: their base has no virtual destructor.)
  switch(method)
  {
  case Guided_denoising_method::Bilateral:
  {
    BilateralNormalFilteringForMeshDenoising algorithm(&data, &set);
    static_cast<MeshDenoisingBase&>(algorithm).denoise(); // public in the base only
    break;
  }
  case Guided_denoising_method::Guided:
  {
    GuidedMeshNormalFiltering algorithm(&data, &set);
    static_cast<MeshDenoisingBase&>(algorithm).denoise(); // public in the base only
    break;
  }
  case Guided_denoising_method::L0:
  {
    MeshDenoisingViaL0Minimization algorithm(&data, &set);
    unsigned_l0_parameters(mesh, set);
    static_cast<MeshDenoisingBase&>(algorithm).denoise(); // public in the base only
    break;
  }
  }
  const TriMesh out = data.getDenoisedMesh();
  if(out.n_vertices() != v.size()) return {};
  std::vector<double> result;
  result.reserve(xyz.size());
  for(std::size_t i = 0; i < v.size(); ++i)
  {
    const TriMesh::Point p = out.point(TriMesh::VertexHandle(int(i)));
    result.insert(result.end(), {p[0], p[1], p[2]});
  }
  return result;
}

} // namespace pme_peer
