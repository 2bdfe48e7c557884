// The denoising peers of the Guided Denoising code (bilateral normal
// filtering, Zheng et al. 2011; guided mesh normal filtering, Zhang et al.
// 2015; L0 minimization, He and Schaefer 2013) behind a plain interface,
// so that the benchmark's translation unit sees neither Qt nor that code's
// OpenMesh traits (MeshSDFilter declares another global TriMesh).
#ifndef PME_BENCHMARK_GUIDED_DENOISING_PEER_H
#define PME_BENCHMARK_GUIDED_DENOISING_PEER_H

#include <vector>

namespace pme_peer {

enum class Guided_denoising_method { Bilateral, Guided, L0 };

// The denoised positions (x, y, z per vertex) of the mesh `xyz`, `triangles`
// (three indices per face) by `method` at the code's default parameters;
// for L0, alpha and lambda from the unsigned mean dihedral angle (see the
// .cpp). Empty on failure.
std::vector<double> guided_denoising(const std::vector<double>& xyz, const std::vector<int>& triangles,
                                     Guided_denoising_method method);

} // namespace pme_peer

#endif
