#include "fragdem/lab/compaction_cache.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "fragdem/core/random.hpp"
#include "fragdem/core/stop_request.hpp"
#include "fragdem/io/atomic_file.hpp"

namespace fragdem::lab {

namespace fs = std::filesystem;

std::string compaction_key(const CompactionSpec& s) {
  const auto& m = s.material;
  // The leading version changes whenever the compaction algorithm does, so that a cache made by
  // an older one is not taken for this one's result (4: floaters grown soft, then pruned; final
  // settle averaged, 4 %; 6: up to 12 prune rounds instead of 3, no step after the last, so that a
  // large box keeps no floater).
  return fmt::format(
      "compaction 6 box {:.17g} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g} r_min {:.17g} ratio "
      "{:.17g} porosity {:.17g} "
      "stress {:.17g} law {} young {:.17g} shear {:.17g} poisson {:.17g} kn {:.17g} ks {:.17g} "
      "moduli {} "
      "density {:.17g} restitution {:.17g} damping {:.17g} stol {:.17g} utol {:.17g} floaters {} "
      "threads {} "
      "max_steps {} seed {}",
      s.box_lo.x(), s.box_lo.y(), s.box_lo.z(), s.box_hi.x(), s.box_hi.y(), s.box_hi.z(), s.r_min,
      s.radius_ratio, s.porosity, s.target_stress, static_cast<int>(m.law), m.young,
      m.shear_modulus, m.poisson, m.kn, m.ks, m.stiffness_from_moduli ? 1 : 0, m.density,
      m.restitution, s.local_damping, s.stress_tolerance, s.unbalanced_tolerance, s.max_floaters,
      s.threads, s.max_steps, s.seed);
}

namespace {
std::string file_of(const std::string& dir, const std::string& key, const char* extension = "txt") {
  return (fs::path(dir) / fmt::format("compaction_{:016x}.{}", hash_name(key), extension)).string();
}
}  // namespace

std::optional<CompactedAssembly> load_compaction(const std::string& dir,
                                                 const CompactionSpec& spec) {
  const std::string key = compaction_key(spec);
  std::ifstream in(file_of(dir, key));
  if (!in) return std::nullopt;
  std::string line;
  if (!std::getline(in, line) || line != "# fragdem compaction v1 " + key) return std::nullopt;
  CompactedAssembly a;
  std::size_t n = 0;
  in >> n;
  for (auto* v : {&a.box_lo, &a.box_hi}) in >> v->x() >> v->y() >> v->z();
  for (double& w : a.wall_stress) in >> w;
  in >> a.mean_stress >> a.porosity >> a.coordination >> a.wall_contacts >> a.floaters >>
      a.removed_floaters >> a.unbalanced_ratio >> a.radius_scale >> a.r_min >> a.r_max >>
      a.placed >> a.steps >> a.servo_steps >> a.scaling_cycles >> a.floater_rounds;
  int converged = 0;
  in >> converged;
  a.converged = converged != 0;
  a.centres.resize(n);
  a.radii.resize(n);
  for (std::size_t i = 0; i < n; ++i)
    in >> a.centres[i].x() >> a.centres[i].y() >> a.centres[i].z() >> a.radii[i];
  std::string end;
  in >> end;
  if (!in || end != "end") return std::nullopt;
  return a;
}

void store_compaction(const std::string& dir, const CompactionSpec& spec,
                      const CompactedAssembly& a) {
  fs::create_directories(dir);
  const std::string key = compaction_key(spec);
  std::string s = "# fragdem compaction v1 " + key + "\n";
  s += fmt::format("{}\n", a.centres.size());
  for (const auto* v : {&a.box_lo, &a.box_hi})
    s += fmt::format("{:.17g} {:.17g} {:.17g}\n", v->x(), v->y(), v->z());
  for (double w : a.wall_stress) s += fmt::format("{:.17g} ", w);
  s += fmt::format(
      "\n{:.17g} {:.17g} {:.17g} {} {} {} {:.17g} {:.17g} {:.17g} {:.17g} {} {} {} {} {} {}\n",
      a.mean_stress, a.porosity, a.coordination, a.wall_contacts, a.floaters, a.removed_floaters,
      a.unbalanced_ratio, a.radius_scale, a.r_min, a.r_max, a.placed, a.steps, a.servo_steps,
      a.scaling_cycles, a.floater_rounds, a.converged ? 1 : 0);
  for (std::size_t i = 0; i < a.centres.size(); ++i)
    s += fmt::format("{:.17g} {:.17g} {:.17g} {:.17g}\n", a.centres[i].x(), a.centres[i].y(),
                     a.centres[i].z(), a.radii[i]);
  s += "end\n";
  io::write_file_atomic(file_of(dir, key), s);
}

CompactionLock::CompactionLock(const std::string& dir, const CompactionSpec& spec) {
  fs::create_directories(dir);
  const std::string path = file_of(dir, compaction_key(spec), "lock");
  fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0)
    throw std::runtime_error(
        fmt::format("cannot open the genesis cache's lock {}: {}", path, std::strerror(errno)));
  // Non-blocking tries, so that the wait can poll the stop request (a blocking flock would
  // sleep through SIGINT when the handler restarts system calls).
  while (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    if (errno != EWOULDBLOCK && errno != EINTR) {
      const int e = errno;
      ::close(fd_);
      throw std::runtime_error(
          fmt::format("cannot lock the genesis cache's lock {}: {}", path, std::strerror(e)));
    }
    waited_ = true;
    try {
      throw_if_stop_requested("the wait for another run's compaction of the same box");
    } catch (...) {
      ::close(fd_);
      throw;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
}

CompactionLock::~CompactionLock() { ::close(fd_); }  // closing the file drops the lock

}  // namespace fragdem::lab
