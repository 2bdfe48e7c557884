// libFuzzer target: the file readers on arbitrary bytes. The first byte
// chooses the reader (0 OFF, 1 OBJ, 2 PLY, 3 STL, 4 .sel, 5 .def, 6 key
// pairs), the rest is the file. A mesh read is prepared (prepare_mesh():
// the tools' repairs), written back in its format and read again. A reader
// or the preparation may refuse the input (Invalid_input); any other
// exception, a crash, a sanitizer report, an allocation above the limit
// given to libFuzzer, an accepted mesh with an index out of range or a
// written file that does not read back with the same vertices is a bug.
// Compiled into the sanitizer preset's test program (test/CMakeLists.txt)
// and run by scripts/fuzz.sh.
#include <Poisson_mesh_editing/IO/deformation_files.h>
#include <Poisson_mesh_editing/IO/key_pairs_file.h>
#include <Poisson_mesh_editing/IO/mesh_file.h>
#include <Poisson_mesh_editing/IO/write_mesh_file.h>
#include <Poisson_mesh_editing/prepare_mesh.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <unistd.h>

namespace pme_fuzz {

namespace PME = Poisson_mesh_editing;

// The side-file readers take a path: one scratch file per process.
const std::string& scratch_path()
{
  static const std::string path = [] {
    char name[] = "/tmp/pme_fuzz_XXXXXX";
    const int fd = mkstemp(name);
    if(fd >= 0) close(fd);
    return std::string(name);
  }();
  return path;
}

void write_scratch(const std::string& body)
{
  std::ofstream out(scratch_path(), std::ios::binary | std::ios::trunc);
  out << body;
}

int readers(const std::uint8_t* data, std::size_t size)
{
  if(size < 1) return 0;
  const int which = data[0] % 7;
  const std::string body(reinterpret_cast<const char*>(data + 1), size - 1);
  static const char* const formats[4] = {"off", "obj", "ply", "stl"};
  try
  {
    if(which < 4)
    {
      std::istringstream in(body, std::ios::binary);
      const PME::Mesh_file file = PME::read_mesh(in, formats[which], "input", body.size());
      for(int v : file.corners)
        if(v < 0 || v >= file.points.rows()) std::abort(); // the reader let a bad index through
      if(!file.points.allFinite()) std::abort();
      PME::check_coordinates(file.points, "input");
      const PME::Prepared_mesh p = PME::prepare_mesh(file);
      const Eigen::Index n = p.mesh.points.rows();
      for(const PME::Triangle& t : p.mesh.triangles)
        for(int v : t)
          if(v < 0 || v >= n) std::abort();
      for(int v : p.vertex_of)
        if(v < 0 || std::size_t(v) >= p.file.number_of_vertices()) std::abort();
      // written back and read again: the file's own vertices
      const PME::Mesh_file w = p.written(p.mesh.points);
      std::ostringstream out(std::ios::binary);
      PME::Mesh_write_options options;
      options.binary = file.binary;
      PME::write_mesh(out, w, formats[which], options);
      std::istringstream back(out.str(), std::ios::binary);
      PME::Mesh_file again;
      try
      {
        again = PME::read_mesh(back, formats[which], "written", out.str().size());
      }
      catch(const PME::Invalid_input&)
      {
        std::abort(); // what we write, we read
      }
      if(which != 3 && again.number_of_vertices() != w.number_of_vertices()) std::abort(); // STL: a soup
      if(which != 3 && again.number_of_faces() != w.number_of_faces()) std::abort();
    }
    else
    {
      write_scratch(body);
      if(which == 4) PME::read_selection_file(scratch_path(), 16);
      else if(which == 5) PME::read_transformation_file(scratch_path());
      else PME::read_key_pairs_file(scratch_path(), 16, 16);
    }
  }
  catch(const PME::Invalid_input&)
  {
  }
  return 0;
}

} // namespace pme_fuzz

int pme_fuzz_readers(const std::uint8_t* data, std::size_t size) { return pme_fuzz::readers(data, size); }
