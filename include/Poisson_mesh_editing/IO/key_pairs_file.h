// Copyright (c) 2026 The Poisson_mesh_editing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PME_IO_KEY_PAIRS_FILE_H
#define PME_IO_KEY_PAIRS_FILE_H

/// \file key_pairs_file.h
/// Reader of key vertex pair files for merging.

// Key vertex pairs for merging: one pair per line, "a b", the indices (from
// 0, in file order) of a vertex on boundary A and one on boundary B; `#`
// starts a comment.

#include <Poisson_mesh_editing/exceptions.h>

#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace Poisson_mesh_editing {

/// \ingroup PkgPoissonMeshEditingIO
/// Reads a key-pairs file for meshes of `vertices_a` and `vertices_b`
/// vertices. Throws `Invalid_input` naming the file and line for an
/// unreadable file, a line without two non-negative integers, an index out
/// of range, or a file without pairs.
template <class = void>
inline std::vector<std::pair<std::size_t, std::size_t>> read_key_pairs_file(const std::string& path,
                                                                             std::size_t vertices_a,
                                                                             std::size_t vertices_b)
{
  std::ifstream in(path);
  if(!in) throw Invalid_input(path + ": cannot be read");
  std::vector<std::pair<std::size_t, std::size_t>> pairs;
  std::string line;
  for(std::size_t number = 1; std::getline(in, line); ++number)
  {
    const std::size_t hash = line.find('#');
    if(hash != std::string::npos) line.erase(hash);
    std::istringstream words(line);
    std::string w[3];
    if(!(words >> w[0])) continue;
    const std::string where = path + ":" + std::to_string(number) + ": ";
    if(!(words >> w[1]) || (words >> w[2])) throw Invalid_input(where + "two vertex indices expected");
    std::size_t v[2];
    for(int k = 0; k < 2; ++k)
    {
      if(w[k].find_first_not_of("0123456789") != std::string::npos || w[k].size() > 18)
        throw Invalid_input(where + "'" + internal::printable(w[k]) + "' is not a vertex index");
      v[k] = std::stoull(w[k]);
    }
    if(v[0] >= vertices_a)
      throw Invalid_input(where + "vertex " + w[0] + " is out of range (mesh A has " + std::to_string(vertices_a) +
                          " vertices)");
    if(v[1] >= vertices_b)
      throw Invalid_input(where + "vertex " + w[1] + " is out of range (mesh B has " + std::to_string(vertices_b) +
                          " vertices)");
    pairs.emplace_back(v[0], v[1]);
  }
  if(pairs.empty()) throw Invalid_input(path + ": no key pair");
  return pairs;
}

} // namespace Poisson_mesh_editing

#endif // PME_IO_KEY_PAIRS_FILE_H
