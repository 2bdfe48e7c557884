// Timing and memory helpers shared by the benchmark programs.
#ifndef PME_BENCHMARK_SUPPORT_H
#define PME_BENCHMARK_SUPPORT_H

#include <Poisson_mesh_editing/shape_generators.h>

#include <CGAL/IO/polygon_soup_io.h>
#include <CGAL/Simple_cartesian.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <vector>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>
#ifdef PME_HAS_TBB
#include <tbb/global_control.h>
#include <new>
#endif

namespace pme_bench {

inline double now_seconds()
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// Best of `repeats` timings of f, in seconds.
template <class F>
double best_time(int repeats, F&& f)
{
  double best = 1e300;
  for(int r = 0; r < repeats; ++r)
  {
    const double t0 = now_seconds();
    f();
    best = std::min(best, now_seconds() - t0);
  }
  return best;
}

// Runs `body` in a child process and returns the child's peak resident
// memory in MiB (or -1 if it failed), so that each measurement's peak is
// its own; the bytes `body` returns come back in `out` (through a pipe).
// The child's standard output is the parent's.
inline double run_isolated_returning(const std::function<std::string()>& body, std::string& out)
{
  out.clear();
  int fd[2];
  if(pipe(fd) != 0) return -1.0;
  std::fflush(stdout);
#ifdef PME_HAS_TBB
  // oneTBB's worker threads do not survive fork(): a child forked after the
  // parent ran parallel loops inherits a scheduler that counts on them and
  // runs its loops on one thread (a large denoising markedly slower).
  // Waiting here for the workers to end gives the child a scheduler of its
  // own, as a fresh process has; the parent starts new workers when it
  // needs them.
  {
    tbb::task_scheduler_handle handle{tbb::attach{}};
    (void)tbb::finalize(handle, std::nothrow);
  }
#endif
  const pid_t pid = fork();
  if(pid == 0)
  {
    close(fd[0]);
    const std::string bytes = body();
    std::size_t sent = 0;
    while(sent < bytes.size())
    {
      const ssize_t k = write(fd[1], bytes.data() + sent, bytes.size() - sent);
      if(k <= 0) _exit(1);
      sent += std::size_t(k);
    }
    close(fd[1]);
    std::fflush(stdout);
    _exit(0);
  }
  close(fd[1]);
  char buffer[1 << 16];
  ssize_t k = 0;
  while((k = read(fd[0], buffer, sizeof buffer)) > 0) out.append(buffer, std::size_t(k));
  close(fd[0]);
  int status = 0;
  struct rusage ru;
  if(pid < 0 || wait4(pid, &status, 0, &ru) < 0 || !WIFEXITED(status) || WEXITSTATUS(status) != 0) return -1.0;
  return double(ru.ru_maxrss) / 1024.0;
}

// The same for a body that returns nothing.
inline double run_isolated(const std::function<void()>& body)
{
  std::string unused;
  return run_isolated_returning([&] { body(); return std::string(); }, unused);
}

// "10000,100000" -> {10000, 100000}
inline std::vector<long> parse_sizes(const std::string& list)
{
  std::vector<long> sizes;
  std::stringstream ss(list);
  std::string tok;
  while(std::getline(ss, tok, ','))
    if(!tok.empty()) sizes.push_back(std::atol(tok.c_str()));
  return sizes;
}

// A triangle file as a soup in file order (empty if unreadable; polygons
// that are not triangles are dropped).
inline Poisson_mesh_editing::Triangle_soup read_soup(const std::string& path)
{
  std::vector<CGAL::Simple_cartesian<double>::Point_3> points;
  std::vector<std::vector<std::size_t>> polygons;
  Poisson_mesh_editing::Triangle_soup s;
  if(!CGAL::IO::read_polygon_soup(path, points, polygons)) return s;
  for(const auto& p : points) s.points.emplace_back(p.x(), p.y(), p.z());
  for(const auto& poly : polygons)
    if(poly.size() == 3) s.triangles.push_back({{int(poly[0]), int(poly[1]), int(poly[2])}});
  return s;
}

// Writes positions X on `triangles` as an OFF file (for the figure script's
// --write options); false if the file cannot be written.
inline bool write_off(const std::string& path, const Eigen::MatrixXd& X,
                      const std::vector<std::array<int, 3>>& triangles)
{
  std::ofstream out(path);
  if(!out) return false;
  out.precision(17);
  out << "OFF\n" << X.rows() << " " << triangles.size() << " 0\n";
  for(Eigen::Index i = 0; i < X.rows(); ++i) out << X(i, 0) << " " << X(i, 1) << " " << X(i, 2) << "\n";
  for(const auto& t : triangles) out << "3 " << t[0] << " " << t[1] << " " << t[2] << "\n";
  return bool(out);
}

// "cube (generated, ...)" -> "cube", "fandisk/noisy_0.3.obj" -> "fandisk_noisy_0.3"
inline std::string file_slug(const std::string& name)
{
  std::string s = name.substr(0, name.find_first_of(" ("));
  if(s.size() > 4 && s.compare(s.size() - 4, 4, ".obj") == 0) s.resize(s.size() - 4);
  for(char& ch : s)
    if(ch == '/') ch = '_';
  return s;
}

} // namespace pme_bench

#endif
