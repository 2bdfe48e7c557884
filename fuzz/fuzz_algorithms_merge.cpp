// The algorithms' fuzz target, its second source (see fuzz_algorithms.cpp):
// the merge, in the unity batch of the merging tests.
#include "fuzz_algorithms_support.h"

#include <Poisson_mesh_editing/Poisson_merger.h>

namespace PME = Poisson_mesh_editing;

void pme_fuzz::merge_with_copy(const Mesh& input, Mesh& m)
{
  attempt(m, [&](Mesh& x) {
    Mesh other = input;
    for(Mesh::Vertex_index v : other.vertices()) other.point(v) = other.point(v) + Kernel::Vector_3(0.0, 0.0, 2.0);
    Mesh out;
    PME::merge_at_boundaries(input, other, out);
    check_finite(out);
    x = out;
  });
}
