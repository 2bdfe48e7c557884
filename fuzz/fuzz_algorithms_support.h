// What the algorithms' fuzz target shares between its two sources
// (fuzz_algorithms.cpp, fuzz_algorithms_merge.cpp: in the sanitizer
// preset's test program, each in the unity batch that instantiates the
// same algorithms, test/CMakeLists.txt).
#ifndef PME_FUZZ_ALGORITHMS_SUPPORT_H
#define PME_FUZZ_ALGORITHMS_SUPPORT_H

#include <Poisson_mesh_editing/exceptions.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <cmath>
#include <cstdlib>

namespace pme_fuzz {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;

// A written result is finite (or the call threw and wrote nothing).
inline void check_finite(const Mesh& m)
{
  for(Mesh::Vertex_index v : m.vertices())
  {
    const Kernel::Point_3& p = m.point(v);
    if(!std::isfinite(p.x()) || !std::isfinite(p.y()) || !std::isfinite(p.z())) std::abort();
  }
}

// Runs call(m); a refusal (Poisson_mesh_editing::Error) is expected.
template <class Call>
void attempt(Mesh& m, const Call& call)
{
  try
  {
    call(m);
  }
  catch(const Poisson_mesh_editing::Error&)
  {
  }
  check_finite(m);
}

// fuzz_algorithms_merge.cpp: `input` merged with a copy of itself, in `m`.
void merge_with_copy(const Mesh& input, Mesh& m);

} // namespace pme_fuzz

#endif // PME_FUZZ_ALGORITHMS_SUPPORT_H
