// Copyright (c) 2026 The Poisson_mesh_editing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PME_IO_DEFORMATION_FILES_H
#define PME_IO_DEFORMATION_FILES_H

/// \file deformation_files.h
/// Readers of the Botsch-Sorkine `.sel` / `.def` deformation files.

// The deformation benchmark format of Botsch and Sorkine (2008), which
// CGAL's Surface_mesh_deformation example reads: a `.sel` file with one
// status per vertex (0 fixed, 1 deformable, 2 handle; lines starting with
// `#` are comments) and a `.def` file with a 4x4 handle transformation
// (row by row, `#` comments).

#include <Poisson_mesh_editing/exceptions.h>
#include <Poisson_mesh_editing/topology.h>
#include <Poisson_mesh_editing/types.h>

#include <Eigen/Core>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace Poisson_mesh_editing {

/// \ingroup PkgPoissonMeshEditingIO
/// Vertex status of a `.sel` file.
enum class Selection_status
{
  Fixed = 0,       ///< held still
  Deformable = 1,  ///< free to move
  Handle = 2       ///< moved by the transformation
};

/// \ingroup PkgPoissonMeshEditingIO
/// Reads a `.sel` file for a mesh of `number_of_vertices` vertices. Throws
/// `Invalid_input` naming the file and line for an unreadable file, a
/// status other than 0, 1, 2, or a count that does not match the mesh.
template <class = void>
inline std::vector<Selection_status> read_selection_file(const std::string& path, std::size_t number_of_vertices)
{
  std::ifstream in(path);
  if(!in) throw Invalid_input(path + ": cannot be read");
  std::vector<Selection_status> out;
  std::string line;
  for(std::size_t number = 1; std::getline(in, line); ++number)
  {
    std::istringstream words(line);
    std::string word;
    if(!(words >> word) || word[0] == '#') continue;
    if(word != "0" && word != "1" && word != "2")
      throw Invalid_input(path + ":" + std::to_string(number) + ": status '" + internal::printable(word) + "' is not 0, 1 or 2");
    std::string extra;
    if(words >> extra && extra[0] != '#')
      throw Invalid_input(path + ":" + std::to_string(number) + ": one status per line expected");
    out.push_back(Selection_status(word[0] - '0'));
  }
  if(out.size() != number_of_vertices)
    throw Invalid_input(path + ": " + std::to_string(out.size()) + " vertex statuses for a mesh of " +
                        std::to_string(number_of_vertices) + " vertices");
  return out;
}

/// \ingroup PkgPoissonMeshEditingIO
/// Reads the 4x4 matrix of a `.def` file (16 numbers row by row; `#`
/// comments). Throws `Invalid_input` naming the file for an unreadable
/// file, a non-number, or fewer or more than 16 numbers.
template <class = void>
inline Eigen::Matrix4d read_transformation_file(const std::string& path)
{
  std::ifstream in(path);
  if(!in) throw Invalid_input(path + ": cannot be read");
  std::vector<double> v;
  std::string line;
  for(std::size_t number = 1; std::getline(in, line); ++number)
  {
    const std::size_t hash = line.find('#');
    if(hash != std::string::npos) line.erase(hash);
    std::istringstream words(line);
    std::string word;
    while(words >> word)
    {
      std::size_t used = 0;
      double x = 0.0;
      try { x = std::stod(word, &used); } catch(const std::exception&) { used = 0; }
      if(used != word.size() || !std::isfinite(x))
        throw Invalid_input(path + ":" + std::to_string(number) + ": '" + internal::printable(word) + "' is not a finite number");
      v.push_back(x);
    }
  }
  if(v.size() != 16)
    throw Invalid_input(path + ": " + std::to_string(v.size()) + " numbers, a 4x4 matrix has 16");
  Eigen::Matrix4d T;
  for(int r = 0; r < 4; ++r)
    for(int c = 0; c < 4; ++c) T(r, c) = v[std::size_t(4 * r + c)];
  return T;
}

/// \ingroup PkgPoissonMeshEditingIO
/// The vertices with `flag[i]` set, split into the groups connected
/// through the edges of `faces` among them (each group sorted, groups in
/// order of their lowest vertex): one boundary condition per group.
template <class = void>
inline std::vector<std::vector<int>> connected_vertex_groups(const std::vector<Triangle>& faces,
                                                             const std::vector<bool>& flag)
{
  return component_members(flagged_vertex_components(faces, flag));
}

} // namespace Poisson_mesh_editing

#endif // PME_IO_DEFORMATION_FILES_H
