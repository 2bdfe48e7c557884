// Copyright (c) 2026 The Poisson_mesh_editing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PME_TOPOLOGY_H
#define PME_TOPOLOGY_H

/// \file topology.h
/// Connectivity of a triangle mesh given as index arrays: vertex rings,
/// vertex-face incidence, connected components and border cycles. The one
/// home of these; every algorithm asks here.

#include <Poisson_mesh_editing/exceptions.h>
#include <Poisson_mesh_editing/internal/base/memory.h>
#include <Poisson_mesh_editing/internal/base/parallel.h>
#include <Poisson_mesh_editing/types.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <numeric>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

namespace Poisson_mesh_editing {

namespace internal {

// Lists of indices, one per vertex or face, in one array: list k is
// items[start[k] .. start[k + 1]). One allocation instead of one per list:
// at 20M faces a vector per list costs a gigabyte of headers and heap
// blocks. The builders below make them directly; the public functions
// that return a vector per list are made from them.
struct Flat_lists
{
  struct Range
  {
    const int* first;
    const int* last;
    const int* begin() const { return first; }
    const int* end() const { return last; }
    std::size_t size() const { return std::size_t(last - first); }
    bool empty() const { return first == last; }
    int front() const { return *first; }
  };

  std::vector<std::uint32_t> start{0};
  std::vector<int> items;

  std::size_t size() const { return start.size() - 1; }
  bool empty() const { return size() == 0; }
  Range operator[](std::size_t k) const { return {items.data() + start[k], items.data() + start[k + 1]}; }

  // Lists of count[k] items each (zeros), to be filled by the caller.
  void from_counts(const std::vector<std::size_t>& count)
  {
    assign_large(start, count.size() + 1, std::uint32_t(0));
    for(std::size_t k = 0; k < count.size(); ++k) start[k + 1] = checked_sum(start[k], count[k]);
    assign_large(items, start.back(), 0);
  }

  // Where each list's next item goes, for a caller filling them in order.
  std::vector<std::uint32_t> cursors() const { return std::vector<std::uint32_t>(start.begin(), start.end() - 1); }

  // Sorts every list and keeps each item once (the lists in parallel on
  // large meshes), then closes the gaps left at the lists' ends.
  void sort_unique()
  {
    std::vector<std::uint32_t> size(this->size());
    for_each_index(size.size(), [&](std::size_t k) {
      int* const first = items.data() + start[k];
      int* const last = items.data() + start[k + 1];
      std::sort(first, last);
      size[k] = std::uint32_t(std::unique(first, last) - first);
    });
    std::size_t end = 0;
    for(std::size_t k = 0; k < size.size(); ++k)
    {
      const std::size_t from = start[k];
      start[k] = std::uint32_t(end);
      std::copy(items.begin() + std::ptrdiff_t(from), items.begin() + std::ptrdiff_t(from + size[k]),
                items.begin() + std::ptrdiff_t(end)); // end <= from: moves down
      end += size[k];
    }
    start.back() = std::uint32_t(end);
    std::vector<int> fitted; // the items without the gaps, in storage of their size
    reserve_large(fitted, end);
    fitted.assign(items.begin(), items.begin() + std::ptrdiff_t(end));
    items.swap(fitted);
  }

  std::vector<std::vector<int>> nested() const
  {
    std::vector<std::vector<int>> out(size());
    for(std::size_t k = 0; k < out.size(); ++k) out[k].assign((*this)[k].begin(), (*this)[k].end());
    return out;
  }

  static std::uint32_t checked_sum(std::uint32_t a, std::size_t b)
  {
    if(b > std::size_t(0xffffffffu - a))
      throw Invalid_input("mesh: too large for the neighbour lists (more than 2^32 entries)");
    return a + std::uint32_t(b);
  }
};

// The faces around every vertex, by increasing face index.
template <class = void>
inline Flat_lists vertex_face_lists(std::size_t n, const std::vector<Triangle>& faces)
{
  std::vector<std::size_t> count;
  assign_large(count, n, std::size_t(0));
  for(const Triangle& t : faces)
    for(int v : t) ++count[std::size_t(v)];
  Flat_lists lists;
  lists.from_counts(count);
  std::vector<std::uint32_t> next = lists.cursors();
  for(std::size_t f = 0; f < faces.size(); ++f)
    for(int v : faces[f]) lists.items[next[std::size_t(v)]++] = int(f);
  return lists;
}

// The neighbours of every vertex through the triangles, sorted, each once.
template <class = void>
inline Flat_lists vertex_ring_lists(std::size_t n, const std::vector<Triangle>& faces)
{
  std::vector<std::size_t> count(n, 0);
  for(const Triangle& t : faces)
    for(int v : t) count[std::size_t(v)] += 2;
  Flat_lists lists;
  lists.from_counts(count);
  std::vector<std::uint32_t> next = lists.cursors();
  for(const Triangle& t : faces)
    for(std::size_t c = 0; c < 3; ++c)
    {
      std::uint32_t& i = next[std::size_t(t[c])];
      lists.items[i++] = t[(c + 1) % 3];
      lists.items[i++] = t[(c + 2) % 3];
    }
  lists.sort_unique();
  return lists;
}

// The faces sharing an edge with each face; see face_adjacency().
template <class = void>
inline Flat_lists face_adjacency_lists(const std::vector<Triangle>& faces)
{
  // The edges (a < b, face) in the order of (a, b, face): bucketed by a
  // (a counting sort), then each bucket, a few edges, sorted by (b, face).
  std::size_t n = 0;
  for(const Triangle& t : faces)
    for(int v : t) n = std::max(n, std::size_t(v) + 1);
  std::vector<std::size_t> start;
  assign_large(start, n + 1, std::size_t(0));
  for(const Triangle& t : faces)
    for(int c = 0; c < 3; ++c) ++start[std::size_t(std::min(t[std::size_t(c)], t[std::size_t((c + 1) % 3)])) + 1];
  std::partial_sum(start.begin(), start.end(), start.begin());
  std::vector<std::pair<int, int>> edges; // (b, face), bucketed by a
  resize_large(edges, 3 * faces.size());
  {
    std::vector<std::size_t> next(start.begin(), start.end() - 1);
    for(std::size_t f = 0; f < faces.size(); ++f)
      for(int c = 0; c < 3; ++c)
      {
        int a = faces[f][std::size_t(c)], b = faces[f][std::size_t((c + 1) % 3)];
        if(a > b) std::swap(a, b);
        edges[next[std::size_t(a)]++] = {b, int(f)};
      }
  }
  for(std::size_t a = 0; a < n; ++a)
    std::sort(edges.begin() + std::ptrdiff_t(start[a]), edges.begin() + std::ptrdiff_t(start[a + 1]));
  // Two passes over the runs of equal edges: count each face's
  // neighbours, then list them in the same order.
  std::vector<std::size_t> count;
  assign_large(count, faces.size(), std::size_t(0));
  Flat_lists adj;
  std::vector<std::uint32_t> next;
  for(int pass = 0; pass < 2; ++pass)
  {
    if(pass == 1)
    {
      adj.from_counts(count);
      next = adj.cursors();
    }
    for(std::size_t a = 0; a < n; ++a)
    {
      const auto first = edges.begin() + std::ptrdiff_t(start[a]), last = edges.begin() + std::ptrdiff_t(start[a + 1]);
      for(auto i = first; i != last;)
      {
        auto j = i;
        while(j != last && j->first == i->first) ++j;
        for(auto x = i; x != j; ++x)
          for(auto y = x + 1; y != j; ++y)
            if(x->second != y->second)
            {
              const std::size_t fx = std::size_t(x->second), fy = std::size_t(y->second);
              if(pass == 0) { ++count[fx]; ++count[fy]; }
              else { adj.items[next[fx]++] = y->second; adj.items[next[fy]++] = x->second; }
            }
        i = j;
      }
    }
  }
  return adj;
}

} // namespace internal

/// \ingroup PkgPoissonMeshEditingTopology
/// The neighbours of every vertex through the triangles, sorted, each once.
template <class = void>
inline std::vector<std::vector<int>> vertex_rings(std::size_t n, const std::vector<Triangle>& faces)
{
  return internal::vertex_ring_lists(n, faces).nested();
}

/// \ingroup PkgPoissonMeshEditingTopology
/// The faces around every vertex, by increasing face index.
template <class = void>
inline std::vector<std::vector<int>> vertex_faces(std::size_t n, const std::vector<Triangle>& faces)
{
  return internal::vertex_face_lists(n, faces).nested();
}

/// \ingroup PkgPoissonMeshEditingTopology
/// The faces sharing an edge with each face (the dual graph), by face index.
/// At a non-manifold edge every pair of its faces is adjacent.
template <class = void>
inline std::vector<std::vector<int>> face_adjacency(const std::vector<Triangle>& faces)
{
  return internal::face_adjacency_lists(faces).nested();
}

/// \ingroup PkgPoissonMeshEditingTopology
/// A labelling of elements into connected components.
struct Components
{
  /// The component of every element, `0 .. count - 1` in order of each
  /// component's lowest element; -1 for an element left out.
  std::vector<int> label;
  /// Number of components.
  std::size_t count = 0;
};

namespace internal {

// Union-find with path halving; the representative of a set is its lowest element.
class Disjoint_sets
{
public:
  explicit Disjoint_sets(std::size_t n) : parent_(n) { std::iota(parent_.begin(), parent_.end(), 0); }
  int find(int i)
  {
    while(parent_[std::size_t(i)] != i) i = parent_[std::size_t(i)] = parent_[std::size_t(parent_[std::size_t(i)])];
    return i;
  }
  void unite(int a, int b)
  {
    const int ra = find(a), rb = find(b);
    if(ra != rb) parent_[std::size_t(std::max(ra, rb))] = std::min(ra, rb);
  }
  // Labels of the elements with keep(i), in order of their lowest element.
  template <class Keep>
  Components labels(const Keep& keep)
  {
    Components c;
    const std::size_t n = parent_.size();
    c.label.assign(n, -1);
    std::vector<int> of_root(n, -1);
    for(std::size_t i = 0; i < n; ++i)
    {
      if(!keep(i)) continue;
      const std::size_t r = std::size_t(find(int(i)));
      if(of_root[r] < 0) of_root[r] = int(c.count++);
      c.label[i] = of_root[r];
    }
    return c;
  }

private:
  std::vector<int> parent_;
};

} // namespace internal

/// \ingroup PkgPoissonMeshEditingTopology
/// The connected components of the `n` vertices through the faces for
/// which `use_face(f)` is true (all faces by default). A vertex on no used
/// face is a component of its own.
template <class FacePredicate>
Components vertex_components(std::size_t n, const std::vector<Triangle>& faces, const FacePredicate& use_face)
{
  internal::Disjoint_sets sets(n);
  for(std::size_t f = 0; f < faces.size(); ++f)
    if(use_face(f))
    {
      sets.unite(faces[f][0], faces[f][1]);
      sets.unite(faces[f][0], faces[f][2]);
    }
  return sets.labels([](std::size_t) { return true; });
}

/// \ingroup PkgPoissonMeshEditingTopology
/// The connected components of the `n` vertices through all the faces.
template <class = void>
inline Components vertex_components(std::size_t n, const std::vector<Triangle>& faces)
{
  return vertex_components(n, faces, [](std::size_t) { return true; });
}

/// \ingroup PkgPoissonMeshEditingTopology
/// The components of the vertices with `flag[i]` set, connected through
/// the mesh edges whose two ends are both flagged; unflagged vertices get
/// label -1.
template <class = void>
inline Components flagged_vertex_components(const std::vector<Triangle>& faces, const std::vector<bool>& flag)
{
  const std::size_t n = flag.size();
  internal::Disjoint_sets sets(n);
  for(const Triangle& t : faces)
    for(std::size_t c = 0; c < 3; ++c)
    {
      const int a = t[c], b = t[(c + 1) % 3];
      if(a < 0 || b < 0 || std::size_t(a) >= n || std::size_t(b) >= n) continue;
      if(flag[std::size_t(a)] && flag[std::size_t(b)]) sets.unite(a, b);
    }
  return sets.labels([&](std::size_t i) { return bool(flag[i]); });
}

/// \ingroup PkgPoissonMeshEditingTopology
/// The elements of each component, each list increasing, components in label order.
template <class = void>
inline std::vector<std::vector<int>> component_members(const Components& c)
{
  std::vector<std::vector<int>> groups(c.count);
  for(std::size_t i = 0; i < c.label.size(); ++i)
    if(c.label[i] >= 0) groups[std::size_t(c.label[i])].push_back(int(i));
  return groups;
}

namespace internal {
template <class = void>
inline std::uint64_t edge_key(int u, int v) { return (std::uint64_t(std::uint32_t(u)) << 32) | std::uint32_t(v); }
} // namespace internal

/// \ingroup PkgPoissonMeshEditingTopology
/// For every vertex, the vertex its outgoing border halfedge points to (-1
/// off the border); a border halfedge runs against its face's edge.
/// `name` names the mesh in errors.
/// \throws Invalid_input naming the element on an edge used twice in one
///   direction (non-manifold or inconsistently oriented) or a vertex on the
///   border twice (a non-manifold border vertex)
template <class = void>
inline std::vector<int> border_successors(std::size_t n, const std::vector<Triangle>& faces,
                                          const std::string& name = "mesh")
{
  using internal::edge_key;
  std::unordered_map<std::uint64_t, int> directed;
  directed.reserve(3 * faces.size());
  for(std::size_t f = 0; f < faces.size(); ++f)
    for(std::size_t c = 0; c < 3; ++c)
    {
      const int u = faces[f][c], v = faces[f][(c + 1) % 3];
      if(!directed.emplace(edge_key(u, v), int(f)).second)
        throw Invalid_input(name + ": the edge from vertex " + std::to_string(u) + " to vertex " + std::to_string(v) +
                            " is used twice in the same direction (faces " +
                            std::to_string(directed[edge_key(u, v)]) + " and " + std::to_string(f) +
                            "): a non-manifold edge or inconsistent orientation");
    }
  std::vector<int> out(n, -1);
  for(const Triangle& t : faces)
    for(std::size_t c = 0; c < 3; ++c)
    {
      const int u = t[c], v = t[(c + 1) % 3];
      if(directed.count(edge_key(v, u))) continue;
      if(out[std::size_t(v)] >= 0)
        throw Invalid_input(name + ": vertex " + std::to_string(v) +
                            " is on the border twice (a non-manifold border vertex)");
      out[std::size_t(v)] = u;
    }
  return out;
}

/// \ingroup PkgPoissonMeshEditingTopology
/// Every border cycle of `border_successors()`, each in border-halfedge
/// order from its lowest vertex, cycles in order of that vertex.
template <class = void>
inline std::vector<std::vector<int>> border_cycles(const std::vector<int>& successors)
{
  std::vector<std::vector<int>> cycles;
  std::vector<char> seen(successors.size(), 0);
  for(std::size_t s = 0; s < successors.size(); ++s)
  {
    if(successors[s] < 0 || seen[s]) continue;
    std::vector<int> c;
    int v = int(s);
    while(!seen[std::size_t(v)])
    {
      seen[std::size_t(v)] = 1;
      c.push_back(v);
      v = successors[std::size_t(v)];
    }
    cycles.push_back(std::move(c));
  }
  return cycles;
}

/// \ingroup PkgPoissonMeshEditingTopology
/// The border cycles `cycles` (of `border_cycles()`) listed for a message,
/// longest first, each by its length and an edge on it, the vertices named
/// by `vertex_name(v)` (e.g. a file's numbering); at most six, then how
/// many more: "12 edges, edge 0,11; 12 edges, edge 72,73".
template <class VertexName>
std::string describe_borders(const std::vector<std::vector<int>>& cycles, VertexName vertex_name)
{
  std::vector<std::size_t> order(cycles.size());
  for(std::size_t c = 0; c < order.size(); ++c) order[c] = c;
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return cycles[a].size() > cycles[b].size(); });
  std::string list;
  const std::size_t shown = std::min<std::size_t>(order.size(), 6);
  for(std::size_t k = 0; k < shown; ++k)
  {
    const std::vector<int>& c = cycles[order[k]];
    list += (k ? "; " : "") + std::to_string(c.size()) + " edges, edge " + std::to_string(vertex_name(c[0])) + "," +
            std::to_string(vertex_name(c[1 % c.size()]));
  }
  if(shown < order.size()) list += "; and " + std::to_string(order.size() - shown) + " more";
  return list;
}

/// \ingroup PkgPoissonMeshEditingTopology
/// The border cycle through the edge `(u, v)` (either direction), or the
/// only border cycle when `u < 0`.
/// \throws Invalid_input naming the mesh if it has no border, several and
///   none chosen, or `(u, v)` is not a border edge
template <class = void>
inline std::vector<int> choose_border(std::size_t n, const std::vector<Triangle>& faces, int u, int v,
                                      const std::string& name = "mesh")
{
  const std::vector<int> out = border_successors(n, faces, name);
  const std::vector<std::vector<int>> cycles = border_cycles(out);
  if(cycles.empty()) throw Invalid_input(name + ": the mesh has no border (it is closed)");
  if(u < 0)
  {
    if(cycles.size() > 1)
    {
      const std::string list = describe_borders(cycles, [](int w) { return w; });
      throw Invalid_input(name + ": the mesh has " + std::to_string(cycles.size()) + " borders (" + list +
                          "); choose one by an edge on it");
    }
    return cycles.front();
  }
  const bool in_range = std::size_t(u) < n && v >= 0 && std::size_t(v) < n;
  int start = -1;
  if(in_range && out[std::size_t(u)] == v) start = u;
  else if(in_range && out[std::size_t(v)] == u) start = v;
  if(start < 0)
    throw Invalid_input(name + ": the halfedge from vertex " + std::to_string(u) + " to vertex " + std::to_string(v) +
                        " is not on a border");
  for(const std::vector<int>& c : cycles)
    if(std::find(c.begin(), c.end(), start) != c.end()) return c;
  throw Invalid_input(name + ": vertex " + std::to_string(start) + " is on no border cycle");
}

} // namespace Poisson_mesh_editing

#endif // PME_TOPOLOGY_H
