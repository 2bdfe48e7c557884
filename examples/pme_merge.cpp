// pme_merge: merging two meshes at open boundaries (Yu et al. 2004, 4.2).
//
//   pme_merge A B -o OUT [--project DX,DY,DZ | --keys FILE | --cylinder PX,PY,PZ,AX,AY,AZ] [--weight W] [options]
//
// Without a correspondence option the two boundaries are matched by arc
// length. --project casts A's boundary onto B along a direction and cuts B
// there; --cylinder wraps it around an axis onto B. Bad input: one line on
// stderr, exit code 1, no output file.
#include "tool_options.h"

#include <Poisson_mesh_editing/IO/key_pairs_file.h>
#include <Poisson_mesh_editing/Poisson_merger.h>
#include <Poisson_mesh_editing/topology.h>

#include <boost/program_options.hpp>

#include <algorithm>
#include <array>
#include <chrono>
#include <functional>
#include <map>
#include <iostream>
#include <sstream>

namespace PME = Poisson_mesh_editing;
namespace po = boost::program_options;
using pme_tool::Mesh;
using pme_tool::Tool_error;

namespace {

// "x,y,z,..." into exactly n finite numbers.
std::vector<double> numbers(const std::string& option, const std::string& text, std::size_t n)
{
  std::vector<double> v;
  std::stringstream in(text);
  std::string item;
  while(std::getline(in, item, ','))
  {
    std::size_t used = 0;
    double x = 0.0;
    try
    {
      x = std::stod(item, &used);
    }
    catch(const std::exception&)
    {
      used = 0;
    }
    if(used == 0 || used != item.size() || !std::isfinite(x))
      throw Tool_error("--" + option + ": '" + item + "' is not a finite number");
    v.push_back(x);
  }
  if(v.size() != n)
    throw Tool_error("--" + option + " takes " + std::to_string(n) + " comma-separated numbers, got " +
                     std::to_string(v.size()));
  return v;
}

// "u,v": a halfedge of the mesh between vertices u and v of its file (a
// border edge). Without the option: none, after checking that the mesh has
// one border, else naming each border by an edge (in the file's vertex
// numbers) and the option.
Mesh::Halfedge_index border_edge(const std::string& option, const std::string& text, const pme_tool::Input_mesh& in)
{
  const Mesh& m = in.mesh;
  if(text.empty())
  {
    const std::vector<std::vector<int>> cycles = PME::border_cycles(
      PME::border_successors(num_vertices(m), in.prepared.mesh.triangles, in.path));
    if(cycles.size() < 2) return Mesh::null_halfedge();
    const std::string list =
      PME::describe_borders(cycles, [&](int v) { return in.prepared.vertex_of[std::size_t(v)]; });
    throw Tool_error(in.path + ": the mesh has " + std::to_string(cycles.size()) + " borders (" + list +
                     "); choose one with --" + option + " U,V");
  }
  const std::vector<double> uv = numbers(option, text, 2);
  long w[2];
  for(int k = 0; k < 2; ++k)
  {
    const double x = uv[std::size_t(k)];
    w[k] = x >= 0.0 && x < 4294967296.0 && x == std::floor(x) ? pme_tool::mesh_vertex(in, std::size_t(x)) : -1;
    if(w[k] < 0)
      throw Tool_error("--" + option + ": " + pme_tool::number_text(x) + " is not a vertex index of " + in.path);
  }
  const auto h = CGAL::halfedge(Mesh::Vertex_index(Mesh::size_type(w[0])), Mesh::Vertex_index(Mesh::size_type(w[1])), m);
  if(!h.second)
    throw Tool_error("--" + option + ": vertices " + text + " of " + in.path + " do not share an edge");
  return h.first;
}


// The merged mesh as a file that keeps both parts' attributes where they
// have them. A merged vertex that was a vertex of a part (a seam vertex:
// of A) keeps that vertex's colour and PLY values; a vertex the merge made
// (the cut's, the refinement's) gets the mean colour of its neighbours
// with one and the values of one of them. A face whose three corners are
// a triangle of its part keeps that face's colour, group, material, PLY
// values and texture coordinates; a face the stitching or the cut made
// gets its part's style and colour from a neighbour and texture
// coordinates where each corner has one coordinate in its part (else
// none). A part without an attribute the other has gets a neutral one
// (white); PLY properties are kept when the parts have the same ones.
PME::Mesh_file merged_file(const PME::Poisson_merger<>& merger, const pme_tool::Input_mesh* const parts[2],
                           const Mesh& result)
{
  using PME::Triangle;
  const std::vector<Triangle>& T = merger.triangles();
  const std::vector<int>& face_part = merger.face_parts();
  std::size_t n = 0;
  for(const Triangle& t : T)
    for(int c = 0; c < 3; ++c) n = std::max(n, std::size_t(t[c]) + 1);
  for(int p = 0; p < 2; ++p)
    for(std::size_t v = 0; v < parts[p]->prepared.vertex_of.size(); ++v)
      n = std::max(n, std::size_t(std::max(0, merger.merged_vertex(p, v))) + 1);
  // the written vertices: those on a face, in order (as write() numbers them)
  std::vector<int> id(n, -1);
  for(const Triangle& t : T)
    for(int c = 0; c < 3; ++c) id[std::size_t(t[c])] = 0;
  int used = 0;
  for(int& k : id)
    if(k == 0) k = used++;
  if(std::size_t(used) != num_vertices(result) || T.size() != num_faces(result))
    throw Tool_error("the merged mesh's numbering is not the merger's (please report this)");
  // each written vertex's origin: (part, vertex of the part's mesh)
  std::vector<std::pair<int, int>> origin(std::size_t(used), {-1, -1});
  for(int p = 0; p < 2; ++p)
    for(std::size_t v = 0; v < parts[p]->prepared.vertex_of.size(); ++v)
    {
      const int m = merger.merged_vertex(p, v);
      if(m >= 0 && id[std::size_t(m)] >= 0 && origin[std::size_t(id[std::size_t(m)])].first < 0)
        origin[std::size_t(id[std::size_t(m)])] = {p, int(v)};
    }
  const PME::Mesh_file* file[2] = {&parts[0]->prepared.file, &parts[1]->prepared.file};
  PME::Mesh_file out;
  out.points = pme_tool::points_of(result);
  out.format = file[0]->format;
  out.had_normals = file[0]->had_normals || file[1]->had_normals;
  out.face_start.assign(1, 0);
  for(const Triangle& t : T)
  {
    for(int c = 0; c < 3; ++c) out.corners.push_back(id[std::size_t(t[c])]);
    out.face_start.push_back(std::uint32_t(out.corners.size()));
  }
  // neighbours of the written vertices and faces
  auto around = std::vector<std::vector<int>>(std::size_t(used));
  for(std::size_t f = 0; f < T.size(); ++f)
    for(int c = 0; c < 3; ++c) around[std::size_t(out.corners[3 * f + std::size_t(c)])].push_back(int(f));
  // fills the unset entries (set[i] == 0) from set neighbours, ring by ring
  auto spread = [](std::vector<char>& set, const std::function<void(std::size_t, std::vector<std::size_t>&)>& next,
                   const std::function<void(std::size_t, const std::vector<std::size_t>&)>& take) {
    std::vector<std::size_t> from;
    for(bool changed = true; changed;)
    {
      changed = false;
      std::vector<std::size_t> now;
      for(std::size_t i = 0; i < set.size(); ++i)
        if(!set[i])
        {
          next(i, from);
          from.erase(std::remove_if(from.begin(), from.end(), [&](std::size_t j) { return !set[j]; }), from.end());
          if(!from.empty())
          {
            take(i, from);
            now.push_back(i);
          }
        }
      for(std::size_t i : now) set[i] = 1;
      changed = !now.empty();
    }
  };
  auto vertex_neighbours = [&](std::size_t v, std::vector<std::size_t>& nb) {
    nb.clear();
    for(int f : around[v])
      for(int c = 0; c < 3; ++c) nb.push_back(std::size_t(out.corners[3 * std::size_t(f) + std::size_t(c)]));
  };
  const std::array<float, 4> white{{1.0f, 1.0f, 1.0f, 1.0f}};
  // vertex colours
  if(!file[0]->vertex_colors.empty() || !file[1]->vertex_colors.empty())
  {
    out.vertex_colors.assign(std::size_t(used), white);
    std::vector<char> set(std::size_t(used), 0);
    for(std::size_t v = 0; v < origin.size(); ++v)
      if(origin[v].first >= 0)
      {
        const PME::Mesh_file& f = *file[origin[v].first];
        if(!f.vertex_colors.empty())
          out.vertex_colors[v] = f.vertex_colors[std::size_t(parts[origin[v].first]->prepared.vertex_of[std::size_t(origin[v].second)])];
        set[v] = 1;
      }
    spread(set, vertex_neighbours, [&](std::size_t v, const std::vector<std::size_t>& from) {
      std::array<float, 4> sum{{0, 0, 0, 0}};
      for(std::size_t u : from)
        for(int k = 0; k < 4; ++k) sum[std::size_t(k)] += out.vertex_colors[u][std::size_t(k)];
      for(int k = 0; k < 4; ++k) out.vertex_colors[v][std::size_t(k)] = sum[std::size_t(k)] / float(from.size());
    });
  }
  auto same_properties = [](const std::vector<PME::Ply_property>& a, const std::vector<PME::Ply_property>& b) {
    if(a.size() != b.size()) return false;
    for(std::size_t k = 0; k < a.size(); ++k)
      if(a[k].name != b[k].name || a[k].type != b[k].type || a[k].count_type != b[k].count_type) return false;
    return true;
  };
  // PLY vertex values (the parts' property lists the same, or one part's)
  const bool vertex_values = (!file[0]->vertex_properties.empty() || !file[1]->vertex_properties.empty()) &&
                             (file[0]->vertex_properties.empty() || file[1]->vertex_properties.empty() ||
                              same_properties(file[0]->vertex_properties, file[1]->vertex_properties));
  std::vector<int> value_vertex(std::size_t(used), -1); // (part * 2^30 + file vertex), -1: none
  if(vertex_values)
  {
    const int with = file[0]->vertex_properties.empty() ? 1 : 0;
    out.vertex_properties = file[with]->vertex_properties;
    std::vector<char> set(std::size_t(used), 0);
    for(std::size_t v = 0; v < origin.size(); ++v)
      if(origin[v].first >= 0 && !file[origin[v].first]->vertex_properties.empty())
      {
        value_vertex[v] = origin[v].first * (1 << 30) + parts[origin[v].first]->prepared.vertex_of[std::size_t(origin[v].second)];
        set[v] = 1;
      }
    spread(set, vertex_neighbours, [&](std::size_t v, const std::vector<std::size_t>& from) { value_vertex[v] = value_vertex[from.front()]; });
    out.vertex_value_start.assign(1, 0);
    for(std::size_t v = 0; v < std::size_t(used); ++v)
    {
      if(value_vertex[v] >= 0)
      {
        const PME::Mesh_file& f = *file[value_vertex[v] >> 30];
        const std::size_t w = std::size_t(value_vertex[v] & ((1 << 30) - 1));
        out.vertex_values.insert(out.vertex_values.end(), f.vertex_values.begin() + f.vertex_value_start[w],
                                 f.vertex_values.begin() + f.vertex_value_start[w + 1]);
      }
      else // zero scalars, empty lists (a list's values start with its count)
        out.vertex_values.insert(out.vertex_values.end(), out.vertex_properties.size(), 0.0);
      out.vertex_value_start.push_back(std::uint32_t(out.vertex_values.size()));
    }
  }
  // each face's triangle of its part, when its corners are one
  std::vector<int> source(T.size(), -1); // triangle of the part's prepared mesh
  for(int p = 0; p < 2; ++p)
  {
    std::map<std::array<int, 3>, int> triangle_of;
    const std::vector<Triangle>& tp = parts[p]->prepared.mesh.triangles;
    for(std::size_t t = 0; t < tp.size(); ++t)
    {
      std::array<int, 3> key{{tp[t][0], tp[t][1], tp[t][2]}};
      std::sort(key.begin(), key.end());
      triangle_of.emplace(key, int(t));
    }
    // the merged vertex's vertex in part p (not only its origin: a seam vertex is in both)
    std::vector<int> in_part(std::size_t(used), -1);
    for(std::size_t v = 0; v < parts[p]->prepared.vertex_of.size(); ++v)
    {
      const int m = merger.merged_vertex(p, v);
      if(m >= 0 && id[std::size_t(m)] >= 0) in_part[std::size_t(id[std::size_t(m)])] = int(v);
    }
    for(std::size_t f = 0; f < T.size(); ++f)
      if(face_part[f] == p)
      {
        std::array<int, 3> key;
        bool whole = true;
        for(int c = 0; c < 3; ++c)
        {
          key[std::size_t(c)] = in_part[std::size_t(out.corners[3 * f + std::size_t(c)])];
          whole = whole && key[std::size_t(c)] >= 0;
        }
        if(!whole) continue;
        std::sort(key.begin(), key.end());
        const auto it = triangle_of.find(key);
        if(it != triangle_of.end()) source[f] = it->second;
      }
  }
  auto face_neighbours = [&](std::size_t f, std::vector<std::size_t>& nb) {
    nb.clear();
    for(int c = 0; c < 3; ++c)
      for(int g : around[std::size_t(out.corners[3 * f + std::size_t(c)])])
        if(face_part[std::size_t(g)] == face_part[f]) nb.push_back(std::size_t(g));
  };
  // the polygon of the part's file a face comes from (or a neighbour's)
  std::vector<int> polygon(T.size(), -1);
  {
    std::vector<char> set(T.size(), 0);
    for(std::size_t f = 0; f < T.size(); ++f)
      if(source[f] >= 0)
      {
        polygon[f] = parts[face_part[f]]->prepared.triangle_origin[std::size_t(source[f])][0];
        set[f] = 1;
      }
    spread(set, face_neighbours, [&](std::size_t f, const std::vector<std::size_t>& from) { polygon[f] = polygon[from.front()]; });
  }
  // face colours, styles and PLY face values
  if(!file[0]->face_colors.empty() || !file[1]->face_colors.empty())
    for(std::size_t f = 0; f < T.size(); ++f)
    {
      const PME::Mesh_file& pf = *file[face_part[f]];
      out.face_colors.push_back(pf.face_colors.empty() || polygon[f] < 0 ? white : pf.face_colors[std::size_t(polygon[f])]);
    }
  if(!file[0]->styles.empty() || !file[1]->styles.empty())
  {
    for(int p = 0; p < 2; ++p)
      for(const std::string& lib : file[p]->material_libraries)
        if(std::find(out.material_libraries.begin(), out.material_libraries.end(), lib) == out.material_libraries.end())
          out.material_libraries.push_back(lib);
    for(std::size_t f = 0; f < T.size(); ++f)
    {
      const PME::Mesh_file& pf = *file[face_part[f]];
      const PME::Obj_face_style style =
        pf.face_styles.empty() || polygon[f] < 0 ? PME::Obj_face_style() : pf.styles[std::size_t(pf.face_styles[std::size_t(polygon[f])])];
      auto it = std::find(out.styles.begin(), out.styles.end(), style);
      if(it == out.styles.end()) it = out.styles.insert(out.styles.end(), style);
      out.face_styles.push_back(int(it - out.styles.begin()));
    }
  }
  const bool face_values = (!file[0]->face_properties.empty() || !file[1]->face_properties.empty()) &&
                           (file[0]->face_properties.empty() || file[1]->face_properties.empty() ||
                            same_properties(file[0]->face_properties, file[1]->face_properties));
  if(face_values)
  {
    out.face_properties = file[file[0]->face_properties.empty() ? 1 : 0]->face_properties;
    out.face_value_start.assign(1, 0);
    for(std::size_t f = 0; f < T.size(); ++f)
    {
      const PME::Mesh_file& pf = *file[face_part[f]];
      if(!pf.face_properties.empty() && polygon[f] >= 0)
        out.face_values.insert(out.face_values.end(), pf.face_values.begin() + pf.face_value_start[std::size_t(polygon[f])],
                               pf.face_values.begin() + pf.face_value_start[std::size_t(polygon[f]) + 1]);
      else
        out.face_values.insert(out.face_values.end(), out.face_properties.size(), 0.0);
      out.face_value_start.push_back(std::uint32_t(out.face_values.size()));
    }
  }
  // texture coordinates: both parts' lists, one after the other
  if(!file[0]->texcoords.empty() || !file[1]->texcoords.empty())
  {
    const int offset[2] = {0, int(file[0]->texcoords.size())};
    out.texcoords = file[0]->texcoords;
    out.texcoords.insert(out.texcoords.end(), file[1]->texcoords.begin(), file[1]->texcoords.end());
    out.texcoord_dimension = std::max(file[0]->texcoord_dimension, file[1]->texcoord_dimension);
    // a vertex's one coordinate in its part (-2: several, -1: none)
    std::vector<int> single[2];
    for(int p = 0; p < 2; ++p)
    {
      const PME::Prepared_mesh& pm = parts[p]->prepared;
      single[p].assign(pm.vertex_of.size(), -1);
      if(file[p]->corner_texcoords.empty()) continue;
      for(std::size_t t = 0; t < pm.mesh.triangles.size(); ++t)
        for(int c = 0; c < 3; ++c)
        {
          const std::array<int, 4>& o = pm.triangle_origin[t];
          const int k = file[p]->corner_texcoords[file[p]->face_start[std::size_t(o[0])] + std::uint32_t(o[std::size_t(1 + c)])];
          int& s1 = single[p][std::size_t(pm.mesh.triangles[t][c])];
          if(k >= 0) s1 = s1 == -1 || s1 == k ? k : -2;
        }
    }
    std::vector<int> in_part[2];
    for(int p = 0; p < 2; ++p)
    {
      in_part[p].assign(std::size_t(used), -1);
      for(std::size_t v = 0; v < parts[p]->prepared.vertex_of.size(); ++v)
      {
        const int m = merger.merged_vertex(p, v);
        if(m >= 0 && id[std::size_t(m)] >= 0) in_part[p][std::size_t(id[std::size_t(m)])] = int(v);
      }
    }
    for(std::size_t f = 0; f < T.size(); ++f)
    {
      const int p = face_part[f];
      std::array<int, 3> k{{-1, -1, -1}};
      if(source[f] >= 0 && !file[p]->corner_texcoords.empty())
      {
        const PME::Prepared_mesh& pm = parts[p]->prepared;
        const std::array<int, 4>& o = pm.triangle_origin[std::size_t(source[f])];
        const Triangle& t = pm.mesh.triangles[std::size_t(source[f])];
        for(int c = 0; c < 3; ++c)
        {
          const int v = in_part[p][std::size_t(out.corners[3 * f + std::size_t(c)])];
          const int slot = int(std::find(t.begin(), t.end(), v) - t.begin());
          const int q = file[p]->corner_texcoords[file[p]->face_start[std::size_t(o[0])] + std::uint32_t(o[std::size_t(1 + slot)])];
          k[std::size_t(c)] = q >= 0 ? q + offset[p] : -1;
        }
      }
      else
        for(int c = 0; c < 3; ++c)
        {
          const int v = in_part[p][std::size_t(out.corners[3 * f + std::size_t(c)])];
          const int q = v >= 0 ? single[p][std::size_t(v)] : -1;
          k[std::size_t(c)] = q >= 0 ? q + offset[p] : -1;
        }
      out.corner_texcoords.insert(out.corner_texcoords.end(), k.begin(), k.end());
    }
  }
  return out;
}

int run(int argc, char** argv)
{
  std::string solver = "auto";
  std::string out, project, keys, cylinder, border_a, border_b, strength = "linear";
  PME::Merge_settings s;
  po::options_description opts("pme_merge: merging two meshes at open boundaries (Yu et al. 2004)\n\n"
                               "  pme_merge A B -o OUT [--project DX,DY,DZ | --keys FILE | --cylinder PX,PY,PZ,AX,AY,AZ]"
                               " [--weight W]\n\nOptions");
  opts.add_options()("help,h", "show this help")("output,o", po::value<std::string>(&out), "output file (.off, .obj, .ply, .stl)")(
    "project", po::value<std::string>(&project), "cast A's boundary onto B along DX,DY,DZ and cut B there")(
    "keys", po::value<std::string>(&keys), "key vertex pairs file: lines 'a b' (vertex of A, vertex of B, from 0)")(
    "cylinder", po::value<std::string>(&cylinder),
    "wrap A's boundary onto B around the axis through PX,PY,PZ along AX,AY,AZ, and cut B there")(
    "weight", po::value<double>(&s.weight)->default_value(s.weight),
    "seam position: 0 on A's boundary, 1 on B's (negative: 1 with --project/--cylinder, else 0.5)")(
    "border-a", po::value<std::string>(&border_a), "U,V: an edge of A's border to merge at (when A has several)")(
    "border-b", po::value<std::string>(&border_b), "U,V: an edge of B's border to merge at (when B has several)")(
    "strength", po::value<std::string>(&strength)->default_value(strength),
    "how far each part adapts: constant, linear or cosine fall-off")(
    "radius", po::value<double>(&s.propagation.influence_radius)->default_value(0.0),
    "influence radius of the seam in mesh units (0: the whole part)")(
    "smooth-seam", po::value<int>(&s.seam_smoothing_rings)->default_value(0),
    "smooth the faces within this many vertex rings of the seam (0: no)")(
    "naive", "keep both parts' gradients (no propagation): the baseline")(
    "edge-cut", "--project / --cylinder: cut B along its own edges (the landing points snapped to vertices) "
                "instead of splitting its faces along the landing curve, and flip no seam edge")(
    "plane-frames", "seam frames from the curves' tangents and mean planes only, not following how the "
                    "surfaces lean along a non-planar seam")(
    "no-reorient", "refuse, instead of reversing B's faces, when the boundaries run the same way")(
    "fixed-faces", "no reshaping of the seam's faces after the solve (flips, collapses): one connectivity "
                   "for every weight, with the slivers the solve made");
  pme_tool::add_solver_option(opts, solver);
  pme_tool::Io_options io;
  io.add_to(opts);
  std::vector<std::string> inputs;
  po::variables_map vm;
  if(!pme_tool::parse_command_line(argc, argv, opts, inputs, vm)) return 0;
  const PME::Automatic_solver_traits traits = pme_tool::solver_from_option(solver);
  const pme_tool::Write_options write = io.write_options();
  if(inputs.size() != 2) throw Tool_error("expected two input meshes, got " + std::to_string(inputs.size()) + " (see --help)");
  if(out.empty()) throw Tool_error("give the output file with -o OUT");
  if(!pme_tool::has_mesh_extension(out)) throw Tool_error(out + ": unsupported output type (use .off, .obj, .ply or .stl)");
  if(int(!project.empty()) + int(!keys.empty()) + int(!cylinder.empty()) > 1)
    throw Tool_error("give at most one of --project, --keys and --cylinder");
  if(!(s.weight <= 1.0)) throw Tool_error("--weight must be at most 1, got " + pme_tool::number_text(s.weight));
  if(s.propagation.influence_radius < 0.0 || !std::isfinite(s.propagation.influence_radius))
    throw Tool_error("--radius must be finite and at least 0");
  if(s.seam_smoothing_rings < 0) throw Tool_error("--smooth-seam must be at least 0");
  using S = PME::Strength_field;
  if(strength == "constant") s.propagation.strength = S::Constant;
  else if(strength == "linear") s.propagation.strength = S::Linear;
  else if(strength == "cosine") s.propagation.strength = S::Cosine;
  else throw Tool_error("--strength must be one of 'constant', 'linear', 'cosine', got '" + strength + "'");
  if(vm.count("naive")) s.mode = PME::Editing_mode::Naive;
  if(vm.count("edge-cut"))
  {
    s.exact_cut = false;
    s.seam_flip_rings = 0;
  }
  if(vm.count("plane-frames")) s.surface_frames = false;
  if(vm.count("no-reorient")) s.reorient = false;
  if(vm.count("fixed-faces")) s.reshape_seam = false;
  if(!project.empty())
  {
    const std::vector<double> d = numbers("project", project, 3);
    s.correspondence = PME::Seam_correspondence::Projection;
    s.direction = Eigen::Vector3d(d[0], d[1], d[2]);
    if(!(s.direction.norm() > 0.0)) throw Tool_error("--project: the direction is zero");
  }
  if(!cylinder.empty())
  {
    const std::vector<double> c = numbers("cylinder", cylinder, 6);
    s.correspondence = PME::Seam_correspondence::Cylindrical_mapping;
    s.axis_point = Eigen::Vector3d(c[0], c[1], c[2]);
    s.axis_direction = Eigen::Vector3d(c[3], c[4], c[5]);
    if(!(s.axis_direction.norm() > 0.0)) throw Tool_error("--cylinder: the axis direction is zero");
  }

  // Options are checked before the meshes are read, so that a bad option is
  // not reported as a fault of a mesh file.
  try
  {
    PME::check_merge_settings(s);
  }
  catch(const PME::Invalid_input& e)
  {
    throw Tool_error(e.what());
  }

  const pme_tool::Input_mesh in_a = pme_tool::read_input_mesh(inputs[0], "pme_merge", !io.no_repair);
  const pme_tool::Input_mesh in_b = pme_tool::read_input_mesh(inputs[1], "pme_merge", !io.no_repair);
  const Mesh& a = in_a.mesh;
  const Mesh& b = in_b.mesh;
  if(!keys.empty())
  {
    s.correspondence = PME::Seam_correspondence::Key_pairs;
    try
    {
      s.key_pairs = PME::read_key_pairs_file(keys, in_a.prepared.merged_vertex_of.size(),
                                             in_b.prepared.merged_vertex_of.size());
    }
    catch(const PME::Invalid_input& e)
    {
      throw Tool_error(e.what());
    }
    // the file's vertex numbers as the repaired meshes number them
    for(auto& k : s.key_pairs)
    {
      const long u = pme_tool::mesh_vertex(in_a, k.first), w = pme_tool::mesh_vertex(in_b, k.second);
      if(u < 0 || w < 0)
        throw Tool_error(keys + ": vertex " + std::to_string(u < 0 ? k.first : k.second) + " of " +
                         (u < 0 ? inputs[0] : inputs[1]) + " is on no face");
      k = {std::size_t(u), std::size_t(w)};
    }
  }
  // With a cut (--project, --cylinder) B's border is not used: B is cut
  // where A's border lands, so several borders of B need no choice.
  const bool b_is_cut = !project.empty() || !cylinder.empty();
  const Mesh::Halfedge_index ha = border_edge("border-a", border_a, in_a),
                             hb = b_is_cut && border_b.empty() ? Mesh::null_halfedge() : border_edge("border-b", border_b, in_b);
  try
  {
    const auto t0 = std::chrono::steady_clock::now();
    PME::Poisson_merger<> merger(a, ha, b, hb, PME::parameters::merge_settings(s, CGAL::parameters::sparse_linear_solver(traits)));
    Mesh result;
    const PME::Merge_report r = merger.write(result);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if(!pme_tool::output_process()) return 0;
    const pme_tool::Input_mesh* const parts[2] = {&in_a, &in_b};
    const PME::Mesh_file written = merged_file(merger, parts, result);
    pme_tool::write_file(out, written, write.for_file(out, in_a.prepared.file), "pme_merge");
    pme_tool::tell_solver("pme_merge", r.solver);
    std::cerr << "pme_merge: wrote " << out << " (" << r.vertices << " vertices, " << r.faces << " faces; seam of "
              << r.seam_vertices << " vertices from boundaries of " << r.boundary_a_vertices << " and "
              << r.boundary_b_vertices << ", weight " << r.weight;
    if(r.cut_faces)
      std::cerr << ", " << r.cut_faces << " faces of B cut out"
                << (r.exact_cut ? " along the landing curve" : " along its edges");
    if(r.reoriented_b) std::cerr << ", B's faces reversed";
    if(r.folded_before_unfolding)
      std::cerr << ", " << r.folded_before_unfolding << " folded faces unfolded (" << r.unfolded_vertices
                << " vertices moved" << (r.seam_ears ? ", " + std::to_string(r.seam_ears) + " seam ears" : std::string()) << ")";
    if(r.flipped_faces) std::cerr << ", WARNING: " << r.flipped_faces << " faces flipped";
    if(r.smoothed_faces) std::cerr << ", " << r.smoothed_faces << " seam faces smoothed";
    if(r.reshape_flips || r.collapsed_vertices)
      std::cerr << ", seam faces reshaped (" << r.reshape_flips << " edges flipped, " << r.collapsed_vertices
                << " vertices collapsed)";
    std::cerr << ", " << seconds << " s)\n";
  }
  catch(const PME::Invalid_input& e)
  {
    std::string what = e.what();
    // a choice of border: the option that makes it
    if(what.find("borders (") != std::string::npos && what.find("choose one") != std::string::npos)
      what += what.rfind("mesh A", 0) == 0 ? " with --border-a U,V" : " with --border-b U,V";
    throw Tool_error(inputs[0] + " + " + inputs[1] + ": " + what);
  }
  return 0;
}

} // namespace

int main(int argc, char** argv)
{
  return pme_tool::run_tool("pme_merge", [&] { return run(argc, argv); });
}
