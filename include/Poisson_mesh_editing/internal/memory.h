// Copyright (c) 2026 The Poisson_mesh_editing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PME_INTERNAL_MEMORY_H
#define PME_INTERNAL_MEMORY_H

// What memory this process holds and can still get, for the choices made
// by size: the automatic solver's budget, the normal filter's overlap.

#include <fstream>
#include <string>
#if defined(__unix__) || defined(__APPLE__)
#include <unistd.h>
#endif

namespace Poisson_mesh_editing {
namespace internal {

// Bytes of memory the system can still give this process: MemAvailable of
// /proc/meminfo where there is one, otherwise the physical memory; 0 when
// neither is known.
inline double available_memory_bytes()
{
  std::ifstream meminfo("/proc/meminfo");
  std::string key;
  double kib = 0.0;
  std::string unit;
  while(meminfo >> key >> kib >> unit)
    if(key == "MemAvailable:") return kib * 1024.0;
#if defined(_SC_PHYS_PAGES) && defined(_SC_PAGESIZE)
  const long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGESIZE);
  if(pages > 0 && page > 0) return double(pages) * double(page);
#endif
  return 0.0;
}

// Bytes this process holds in memory (resident set, /proc/self/statm); 0
// where it is not known.
inline double resident_memory_bytes()
{
  std::ifstream statm("/proc/self/statm");
  double size = 0.0, resident = 0.0;
  if(!(statm >> size >> resident)) return 0.0;
#if defined(_SC_PAGESIZE)
  const long page = sysconf(_SC_PAGESIZE);
  return page > 0 ? resident * double(page) : 0.0;
#else
  return resident * 4096.0;
#endif
}

} // namespace internal
} // namespace Poisson_mesh_editing

#endif // PME_INTERNAL_MEMORY_H
