// libFuzzer target: the file readers on arbitrary bytes. The first byte
// chooses the reader (0 OFF, 1 OBJ, 2 PLY, 3 .sel, 4 .def, 5 key pairs),
// the rest is the file. A reader may refuse the input (Invalid_input); any
// other exception, a crash, a sanitizer report, an allocation above the
// limit given to libFuzzer or an accepted mesh with an index out of range is
// a bug. Run by scripts/fuzz.sh.
#include <Poisson_mesh_editing/IO/deformation_files.h>
#include <Poisson_mesh_editing/IO/key_pairs_file.h>
#include <Poisson_mesh_editing/IO/mesh_file.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <unistd.h>

namespace PME = Poisson_mesh_editing;

namespace {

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

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  if(size < 1) return 0;
  const int which = data[0] % 6;
  const std::string body(reinterpret_cast<const char*>(data + 1), size - 1);
  static const char* const formats[3] = {"off", "obj", "ply"};
  try
  {
    if(which < 3)
    {
      std::istringstream in(body, std::ios::binary);
      const PME::Indexed_shape s = PME::read_triangle_mesh(in, formats[which], "input", body.size());
      for(const PME::Triangle& t : s.triangles)
        for(int v : t)
          if(v < 0 || v >= s.points.rows()) std::abort(); // the reader let a bad index through
      if(!s.points.allFinite()) std::abort();
      PME::check_coordinates(s.points, "input");
    }
    else
    {
      write_scratch(body);
      if(which == 3) PME::read_selection_file(scratch_path(), 16);
      else if(which == 4) PME::read_transformation_file(scratch_path());
      else PME::read_key_pairs_file(scratch_path(), 16, 16);
    }
  }
  catch(const PME::Invalid_input&)
  {
  }
  return 0;
}
