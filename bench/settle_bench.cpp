// Peer benchmark, problem A "granular settle" (see ../shared/bench/README.md and bench/README.md).
//
// Reads the shared starting geometry (settle_<N>.xyzr: id x y z r, settle_<N>.box: xlo xhi ylo
// yhi zlo zhi), builds a World with one Hertz-Mindlin material (E = 1e7 Pa, nu = 0.25,
// rho = 2500 kg/m^3, e = 0.5, mu = 0.5), gravity 9.81 m/s^2 along -z and five plane walls
// (floor z = 0, x = 0, x = xhi, y = 0, y = yhi), then runs `--settle` untimed and `--steps` timed
// steps at dt = 1e-5 s with a 0.2 mm Verlet skin, the same problem the LIGGGHTS and LAMMPS inputs
// in ../shared/bench/peers run.
//
// Reports particle-steps per second of the timed part (N x steps / wall seconds), the contact
// count (sphere-sphere + sphere-wall touching pairs), neighbour rebuilds, kinetic energy and
// the process's peak resident set (VmHWM of /proc/self/status).  The peak covers the whole
// process lifetime -- reading the geometry, building the World, the first neighbour build and
// the run -- which is what /usr/bin/time -v reports for the peers too; the resident set before
// the World is built is printed alongside so the engine's own share can be told apart.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "fragdem/engine/engine.hpp"
#include "fragdem/world/world.hpp"

namespace {

using fragdem::Vec3;
namespace fw = fragdem::world;
namespace fe = fragdem::engine;

// Value of a "Key:   123 kB" line of /proc/self/status, in bytes; -1 when unavailable.
long long proc_status_bytes(const char* key) {
  std::ifstream in("/proc/self/status");
  std::string line;
  const std::string k = std::string(key) + ":";
  while (std::getline(in, line)) {
    if (line.rfind(k, 0) == 0) {
      std::istringstream ss(line.substr(k.size()));
      long long v = 0;
      std::string unit;
      ss >> v >> unit;
      return unit == "kB" ? v * 1024 : v;
    }
  }
  return -1;
}

struct Sphere {
  Vec3 x;
  double r;
};

std::vector<Sphere> read_xyzr(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open " + path);
  std::vector<Sphere> s;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream ss(line);
    long long id = 0;
    double x = 0, y = 0, z = 0, r = 0;
    if (!(ss >> id >> x >> y >> z >> r))
      throw std::runtime_error("bad line in " + path + ": " + line);
    s.push_back({Vec3(x, y, z), r});
  }
  return s;
}

std::array<double, 6> read_box(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open " + path);
  std::array<double, 6> b{};
  for (double& v : b)
    if (!(in >> v)) throw std::runtime_error("bad box file " + path);
  return b;
}

fw::Wall plane(const char* name, const Vec3& point, const Vec3& normal) {
  fw::Wall w;
  w.name = name;
  w.shape = fw::WallShape::kPlane;
  w.point = point;
  w.start_point = point;
  w.normal = normal;
  w.material = 0;
  return w;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"fragdem peer benchmark, problem A: granular settle"};
  std::string geom, xyzr, box, json_path;
  int settle = 1000, steps = 1000, threads = 1, sort_every = 20;
  double dt = 1e-5, skin = 2e-4;
  app.add_option("--geom", geom, "geometry prefix: reads PREFIX.xyzr and PREFIX.box");
  app.add_option("--xyzr", xyzr, "sphere file (id x y z r), overrides --geom");
  app.add_option("--box", box, "box file (xlo xhi ylo yhi zlo zhi), overrides --geom");
  app.add_option("--settle", settle, "untimed steps before the timed part")->capture_default_str();
  app.add_option("--steps", steps, "timed steps")->capture_default_str();
  app.add_option("--threads,-t", threads, "OpenMP threads")->capture_default_str();
  app.add_option("--dt", dt, "time step [s]")->capture_default_str();
  app.add_option("--skin", skin, "Verlet skin [m]")->capture_default_str();
  app.add_option("--sort-every", sort_every, "spatial sort every N rebuilds (0 = never)")
      ->capture_default_str();
  app.add_option("--json", json_path, "write the result as JSON to this file");
  bool first_order_energy = false;
  app.add_flag(
      "--first-order-energy", first_order_energy,
      "book dashpot dissipation at the half-step velocity (run.exact_dissipation = false)");
  CLI11_PARSE(app, argc, argv);
  if (xyzr.empty()) xyzr = geom + ".xyzr";
  if (box.empty()) box = geom + ".box";
  if ((geom.empty() && (xyzr == ".xyzr" || box == ".box")) || steps <= 0 || settle < 0) {
    std::cerr << "need --geom PREFIX (or --xyzr and --box) and steps > 0\n";
    return 2;
  }

  try {
    const long long rss_start = proc_status_bytes("VmRSS");
    auto spheres = read_xyzr(xyzr);
    const auto b = read_box(box);
    const std::size_t n = spheres.size();

    fw::World world;
    fw::Material m;
    m.name = "glass";
    m.density = 2500;
    m.law = fw::LawKind::kHertzMindlin;
    m.young = 1e7;
    m.poisson = 0.25;
    m.shear_modulus = m.young / (2 * (1 + m.poisson));
    m.friction = 0.5;
    m.restitution = 0.5;
    world.materials.push_back(m);
    world.gravity = Vec3(0, 0, -9.81);
    world.particles.reserve(n);
    for (const auto& s : spheres) {
      fw::ParticleInit p;
      p.radius = s.r;
      p.position = s.x;
      p.material = 0;
      p.density = m.density;
      world.particles.add(p);
    }
    std::vector<Sphere>().swap(spheres);  // the reader's copy must not count in the peak
    world.walls.push_back(plane("floor", Vec3(0, 0, b[4]), Vec3(0, 0, 1)));
    world.walls.push_back(plane("x0", Vec3(b[0], 0, 0), Vec3(1, 0, 0)));
    world.walls.push_back(plane("x1", Vec3(b[1], 0, 0), Vec3(-1, 0, 0)));
    world.walls.push_back(plane("y0", Vec3(0, b[2], 0), Vec3(0, 1, 0)));
    world.walls.push_back(plane("y1", Vec3(0, b[3], 0), Vec3(0, -1, 0)));

    fe::EngineOptions opt;
    opt.dt = dt;
    opt.skin = skin;
    opt.threads = threads;
    opt.sort_every = sort_every;
    opt.exact_dissipation = !first_order_energy;
    fe::Engine engine(world, opt);

    using clock = std::chrono::steady_clock;
    const auto t0 = clock::now();
    engine.initialise();
    // Diagnostics (strain/kinetic energy, mean forces) only on the last step of each phase,
    // as the peers print thermo output only every 1000 steps.
    for (int s = 0; s < settle; ++s) engine.step(s + 1 == settle);
    const auto t1 = clock::now();
    const std::size_t contacts_settled = engine.diagnostics().contacts;
    const double ke_settled = engine.energy().kinetic();
    const long long builds_settled = engine.neighbors().builds;
    const std::size_t pairs_settled = engine.neighbors().pairs.size();

    const auto t2 = clock::now();
    for (int s = 0; s < steps; ++s) engine.step(s + 1 == steps);
    const auto t3 = clock::now();

    const double settle_s = std::chrono::duration<double>(t1 - t0).count();
    const double timed_s = std::chrono::duration<double>(t3 - t2).count();
    const double rate = static_cast<double>(n) * steps / timed_s;
    const auto& e = engine.energy();
    const std::size_t contacts_end = engine.diagnostics().contacts;
    const long long builds_timed = engine.neighbors().builds - builds_settled;
    const long long hwm = proc_status_bytes("VmHWM");
    const double hwm_pp = hwm > 0 ? static_cast<double>(hwm) / static_cast<double>(n) : -1;
    const double engine_pp = hwm > 0 && rss_start > 0
                                 ? static_cast<double>(hwm - rss_start) / static_cast<double>(n)
                                 : -1;

    std::printf(
        "fragdem settle: %zu particles, %d threads (engine reports %d), dt %.3g s, skin %.3g m\n",
        n, threads, engine.threads(), engine.dt(), skin);
    std::printf("  untimed: %d steps in %.3f s (incl. initialise)\n", settle, settle_s);
    std::printf("  timed:   %d steps in %.3f s  ->  %.3f M particle-steps/s\n", steps, timed_s,
                rate * 1e-6);
    std::printf("  contacts: %zu after settle, %zu at end (sphere-sphere + sphere-wall)\n",
                contacts_settled, contacts_end);
    std::printf("  verlet pairs: %zu after settle, %zu at end; wall pairs at end %zu\n",
                pairs_settled, engine.neighbors().pairs.size(),
                engine.neighbors().wall_pairs.size());
    std::printf("  neighbour rebuilds: %lld total, %lld in the timed part\n",
                engine.neighbors().builds, builds_timed);
    std::printf(
        "  kinetic energy: %.6e J after settle, %.6e J at end (rot %.3e J); strain %.3e J\n",
        ke_settled, e.kinetic(), e.kinetic_rotational, e.strain);
    std::printf("  energy residual %.3e J (gravity work %.6e J)\n", e.residual(), e.gravity_work);
    std::printf(
        "  peak RSS (VmHWM, whole process incl. startup and geometry read): %.1f MB = %.0f "
        "B/particle"
        " (RSS before the World: %.1f MB; peak minus that: %.0f B/particle)\n",
        hwm / 1e6, hwm_pp, rss_start / 1e6, engine_pp);

    if (!json_path.empty()) {
      nlohmann::json j;
      j["code"] = "fragdem";
      j["problem"] = "settle";
      j["geometry"] = xyzr;
      j["particles"] = n;
      j["threads"] = threads;
      j["dt"] = engine.dt();
      j["skin"] = skin;
      j["settle_steps"] = settle;
      j["timed_steps"] = steps;
      j["settle_s"] = settle_s;
      j["timed_s"] = timed_s;
      j["particle_steps_per_s"] = rate;
      j["contacts_after_settle"] = contacts_settled;
      j["contacts_end"] = contacts_end;
      j["verlet_pairs_end"] = engine.neighbors().pairs.size();
      j["rebuilds_total"] = engine.neighbors().builds;
      j["rebuilds_timed"] = builds_timed;
      j["kinetic_after_settle_J"] = ke_settled;
      j["kinetic_end_J"] = e.kinetic();
      j["kinetic_rotational_end_J"] = e.kinetic_rotational;
      j["energy_residual_J"] = e.residual();
      j["peak_rss_bytes"] = hwm;
      j["rss_before_world_bytes"] = rss_start;
      j["peak_rss_bytes_per_particle"] = hwm_pp;
      j["peak_minus_start_bytes_per_particle"] = engine_pp;
      j["peak_rss_note"] =
          "VmHWM of the whole process: includes startup, geometry read and first build";
      std::ofstream out(json_path);
      out << j.dump(2) << "\n";
    }
  } catch (const std::exception& ex) {
    std::cerr << "fragdem_bench_settle: " << ex.what() << "\n";
    return 1;
  }
  return 0;
}
