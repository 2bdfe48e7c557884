// Copyright (c) 2026 The Poisson_mesh_editing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PME_INTERNAL_BASE_PARALLEL_H
#define PME_INTERNAL_BASE_PARALLEL_H

// One loop over independent items, run by oneTBB when the library is built
// with it (PME_HAS_TBB) and there are enough items, serially otherwise.
// Every per-face and per-vertex loop of the algorithms goes through it.

#ifdef PME_HAS_TBB
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#endif

#include <cstddef>

namespace Poisson_mesh_editing {
namespace internal {

/// Items below this count are processed serially.
constexpr std::size_t parallel_threshold = 2048;

// `grain`: the fewest items a task takes; `threshold`: the fewest items run
// in parallel (a loop over a few costly items, such as row blocks, lowers both).
template <class Body>
void for_each_index(std::size_t n, const Body& body, std::size_t grain = 1024,
                    std::size_t threshold = parallel_threshold)
{
#ifdef PME_HAS_TBB
  if(n >= threshold)
  {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, grain), [&](const tbb::blocked_range<std::size_t>& r) {
      for(std::size_t i = r.begin(); i != r.end(); ++i) body(i);
    });
    return;
  }
#endif
  (void)grain;
  (void)threshold;
  for(std::size_t i = 0; i < n; ++i) body(i);
}

} // namespace internal
} // namespace Poisson_mesh_editing

#endif // PME_INTERNAL_BASE_PARALLEL_H
