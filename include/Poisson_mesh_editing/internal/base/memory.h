// Copyright (c) 2026 The Poisson_mesh_editing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PME_INTERNAL_BASE_MEMORY_H
#define PME_INTERNAL_BASE_MEMORY_H

// What memory this process holds and can still get, for the choices made
// by size: the automatic solver's budget, the normal filter's overlap; and
// the advice that lets a large array's pages come in 2 MB at a time.

#include <Eigen/Core>

#include <cstddef>
#include <cstdint>
#include <fstream>
#include <string>
#include <vector>
#if defined(__unix__) || defined(__APPLE__)
#include <unistd.h>
#endif
#if defined(__linux__)
#include <sys/mman.h>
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

// Asks the system to back the whole 2 MB pages inside [p, p + bytes) with
// transparent huge pages, for a block about to be filled for the first
// time. Where Linux gives huge pages only to the ranges that ask for them
// (its "madvise" mode, Debian's default), the pages of a fresh block of
// many megabytes otherwise come in 4 KB at a time, each by a page fault:
// at 1M vertices, some 3 GB of arrays and factor are first touched that
// way, and the faults cost time (measured on the manual's performance
// page). Blocks under 4 MB are left alone, as is every system without
// MADV_HUGEPAGE; the advice is only advice, and its failure changes nothing.
inline void advise_huge_pages(const void* p, std::size_t bytes)
{
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  constexpr std::uintptr_t huge = std::uintptr_t(1) << 21;
  if(p == nullptr || bytes < (std::size_t(4) << 20)) return;
  const std::uintptr_t first = (reinterpret_cast<std::uintptr_t>(p) + huge - 1) & ~(huge - 1);
  const std::uintptr_t last = (reinterpret_cast<std::uintptr_t>(p) + bytes) & ~(huge - 1);
  if(last > first) (void)madvise(reinterpret_cast<void*>(first), std::size_t(last - first), MADV_HUGEPAGE);
#else
  (void)p;
  (void)bytes;
#endif
}

// v.reserve(n), its storage advised as above: for a vector about to be
// filled to n items (by assign, resize or push_back).
template <class T, class Allocator>
void reserve_large(std::vector<T, Allocator>& v, std::size_t n)
{
  if(v.capacity() >= n) return;
  v.reserve(n);
  advise_huge_pages(v.data(), v.capacity() * sizeof(T));
}

// v.resize(n) into storage advised as above.
template <class T, class Allocator>
void resize_large(std::vector<T, Allocator>& v, std::size_t n)
{
  reserve_large(v, n);
  v.resize(n);
}

// v.assign(n, value) into storage advised as above.
template <class T, class Allocator>
void assign_large(std::vector<T, Allocator>& v, std::size_t n, const T& value)
{
  v.clear(); // nothing to copy into the new storage
  reserve_large(v, n);
  v.assign(n, value);
}

// m.resize(rows, cols) into storage advised as above (kept, with its
// values, when m has that size already).
template <class Derived>
void resize_large(Eigen::PlainObjectBase<Derived>& m, Eigen::Index rows, Eigen::Index cols)
{
  if(m.rows() == rows && m.cols() == cols) return;
  m.resize(rows, cols);
  advise_huge_pages(m.data(), std::size_t(m.size()) * sizeof(typename Derived::Scalar));
}

} // namespace internal
} // namespace Poisson_mesh_editing

#endif // PME_INTERNAL_BASE_MEMORY_H
