// Peer benchmark, problem B "bonded block" (see ../shared/bench/README.md and bench/README.md).
//
// Reads the shared starting geometry (block.xyzr: id x y z r, 17^3 FCC cells of touching
// spheres; block.platens: z of the bottom and the top platen), bonds every pair whose centres
// are closer than 2R + 1e-5 m with a parallel bond (111,078 bonds), puts a plane platen at each
// z and drives them toward each other at 0.05 m/s each, then runs `--warm` untimed and
// `--steps` timed steps at dt = 5e-6 s, no gravity, no damping -- the problem the Yade and
// ESyS-Particle scripts in ../shared/bench/peers run.
//
// Parameters, chosen to match the peers' (see the comments of peers/yade_block.py and
// peers/esys_block.py):
//   balls        r = 1 mm, rho = 2500 kg/m^3
//   bonds        radius = R (multiplier 1), normal stiffness kn A = 1.5708e4 N/m, i.e.
//                kn = 1.5708e4 / (pi R^2) N/m^3; ks = 0.4 kn (Yade's poisson = ks/kn = 0.4);
//                tensile and shear strength 1e12 Pa (none breaks)
//   contacts     linear, kn = 1.5708e4 N/m, ks = 0.4 kn, friction 0.5, restitution 1 (no
//                damping); the platens use the same law (platen material kn = 1e30, so the
//                series rule leaves the ball's stiffness)
// In fragdem a parallel bond acts in parallel with the contact of its two balls (Potyondy &
// Cundall 2004), so a compressed bonded pair is about twice as stiff as in Yade (CohFrictPhys
// replaces the contact) and ESyS (bonds exclude the frictional interaction); --contact-kn
// changes the contact stiffness (with --platen-kn to keep the platens' own) to see how much of
// the platen force that accounts for.
//
// Prints a `RESULT code=fragdem problem=block ...` line in the peers' style, the particle-steps
// and bond-steps per second of the timed part and the platen forces at the end.
#include <CLI/CLI.hpp>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "fragdem/engine/engine.hpp"
#include "fragdem/genesis/touching_pairs.hpp"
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

struct Spheres {
  std::vector<Vec3> x;
  std::vector<double> r;
};

Spheres read_xyzr(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open " + path);
  Spheres s;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream ss(line);
    long long id = 0;
    double x = 0, y = 0, z = 0, r = 0;
    if (!(ss >> id >> x >> y >> z >> r))
      throw std::runtime_error("bad line in " + path + ": " + line);
    s.x.emplace_back(x, y, z);
    s.r.push_back(r);
  }
  return s;
}

// CPU time of the whole process (all threads) [s]: on a shared machine the wall time of a
// single-threaded run also counts the time other jobs held the core.
double process_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

fw::Wall plane(const char* name, double z, double nz, double vz) {
  fw::Wall w;
  w.name = name;
  w.shape = fw::WallShape::kPlane;
  w.point = w.start_point = Vec3(0, 0, z);
  w.normal = Vec3(0, 0, nz);
  w.velocity = Vec3(0, 0, vz);
  w.material = 1;
  return w;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"fragdem peer benchmark, problem B: bonded block"};
  std::string geom, xyzr, platens, json_path;
  int warm = 200, steps = 1000, threads = 1, sort_every = 20;
  double dt = 5e-6, skin = 2e-4, platen_speed = 0.05;
  double bond_k = 1.5708e4, shear_ratio = 0.4, strength = 1e12, gap = 1e-5;
  double contact_kn = 1.5708e4, platen_kn = -1, friction = 0.5;
  app.add_option("--geom", geom, "geometry prefix: reads PREFIX.xyzr and PREFIX.platens");
  app.add_option("--xyzr", xyzr, "sphere file (id x y z r), overrides --geom");
  app.add_option("--platens", platens, "platen file (z_bottom z_top), overrides --geom");
  app.add_option("--warm", warm, "untimed steps before the timed part")->capture_default_str();
  app.add_option("--steps", steps, "timed steps")->capture_default_str();
  app.add_option("--threads,-t", threads, "OpenMP threads")->capture_default_str();
  app.add_option("--dt", dt, "time step [s]")->capture_default_str();
  app.add_option("--skin", skin, "Verlet skin [m]")->capture_default_str();
  app.add_option("--sort-every", sort_every, "spatial sort every N rebuilds (0 = never)")
      ->capture_default_str();
  app.add_option("--platen-speed", platen_speed, "speed of each platen toward the other [m/s]")
      ->capture_default_str();
  app.add_option("--bond-k", bond_k, "bond normal stiffness kn A [N/m]")->capture_default_str();
  app.add_option("--shear-ratio", shear_ratio, "ks / kn of bonds and contacts")
      ->capture_default_str();
  app.add_option("--strength", strength, "bond tensile and shear strength [Pa]")
      ->capture_default_str();
  app.add_option("--gap", gap, "bond every pair with |x_i - x_j| <= r_i + r_j + gap [m]")
      ->capture_default_str();
  app.add_option("--contact-kn", contact_kn, "linear contact normal stiffness [N/m]")
      ->capture_default_str();
  app.add_option("--platen-kn", platen_kn,
                 "ball-platen normal stiffness [N/m] (default: --contact-kn)");
  app.add_option("--friction", friction, "contact friction coefficient")->capture_default_str();
  app.add_option("--json", json_path, "write the result as JSON to this file");
  CLI11_PARSE(app, argc, argv);
  if (xyzr.empty()) xyzr = geom + ".xyzr";
  if (platens.empty()) platens = geom + ".platens";
  if ((geom.empty() && (xyzr == ".xyzr" || platens == ".platens")) || steps <= 0 || warm < 0) {
    std::cerr << "need --geom PREFIX (or --xyzr and --platens) and steps > 0\n";
    return 2;
  }

  try {
    const long long rss_start = proc_status_bytes("VmRSS");
    auto spheres = read_xyzr(xyzr);
    double zbot = 0, ztop = 0;
    {
      std::ifstream in(platens);
      if (!(in >> zbot >> ztop)) throw std::runtime_error("bad platen file " + platens);
    }
    const std::size_t n = spheres.x.size();
    double rmin = 1e300;
    for (double r : spheres.r) rmin = std::min(rmin, r);

    fw::World world;
    fw::Material ball;
    ball.name = "ball";
    ball.density = 2500;
    ball.law = fw::LawKind::kLinear;
    ball.kn = contact_kn;
    ball.ks = shear_ratio * contact_kn;
    ball.friction = friction;
    ball.restitution = 1.0;  // no damping
    fw::Material platen = ball;
    platen.name = "platen";
    platen.kn = platen.ks = 1e30;  // rigid: series rule leaves the ball's stiffness
    world.materials = {ball, platen};
    if (platen_kn > 0) {
      fw::InteractionOverride o;
      o.material_a = 0;
      o.material_b = 1;
      o.kn = platen_kn;
      o.ks = shear_ratio * platen_kn;
      world.overrides.push_back(o);
    }
    world.particles.reserve(n);
    for (std::size_t i = 0; i < n; ++i) {
      fw::ParticleInit p;
      p.radius = spheres.r[i];
      p.position = spheres.x[i];
      p.material = 0;
      p.density = ball.density;
      world.particles.add(p);
    }
    const auto pairs = fragdem::genesis::touching_pairs(spheres.x, spheres.r, gap);
    world.bonds.reserve(pairs.size());
    for (const auto& [a, b] : pairs) {
      fw::BondParams bp;
      bp.radius = std::min(spheres.r[a], spheres.r[b]);
      const double area = std::numbers::pi * bp.radius * bp.radius;
      bp.kn = bond_k / area;
      bp.ks = shear_ratio * bp.kn;
      bp.tensile_strength = bp.shear_strength = strength;
      world.bonds.add(world.particles.id[a], world.particles.id[b], bp,
                      spheres.x[b] - spheres.x[a]);
    }
    const std::size_t nbonds = world.bonds.size();
    spheres = Spheres{};  // the reader's copy must not count in the peak
    world.walls.push_back(plane("bottom", zbot, 1.0, platen_speed));
    world.walls.push_back(plane("top", ztop, -1.0, -platen_speed));

    fe::EngineOptions opt;
    opt.dt = dt;
    opt.skin = skin;
    opt.threads = threads;
    opt.sort_every = sort_every;
    fe::Engine engine(world, opt);

    using clock = std::chrono::steady_clock;
    const auto t0 = clock::now();
    engine.initialise();
    for (int s = 0; s < warm; ++s) engine.step(s + 1 == warm);
    const auto t1 = clock::now();
    const long long builds_warm = engine.neighbors().builds;
    const auto t2 = clock::now();
    const double cpu2 = process_cpu_seconds();
    for (int s = 0; s < steps; ++s) engine.step(s + 1 == steps);
    const auto t3 = clock::now();
    const double timed_cpu_s = process_cpu_seconds() - cpu2;

    const double warm_s = std::chrono::duration<double>(t1 - t0).count();
    const double timed_s = std::chrono::duration<double>(t3 - t2).count();
    const double rate = static_cast<double>(n) * steps / timed_s;
    const double bond_rate = static_cast<double>(nbonds) * steps / timed_s;
    const auto& e = engine.energy();
    const auto& d = engine.diagnostics();
    const double top_f = world.walls[1].force.z();
    const double bot_f = world.walls[0].force.z();
    const long long hwm = proc_status_bytes("VmHWM");

    std::printf(
        "fragdem block: %zu particles, %zu bonds (%zu intact at end), %d threads (engine reports "
        "%d), "
        "dt %.3g s, skin %.3g m\n",
        n, nbonds, world.bonds.size(), threads, engine.threads(), engine.dt(), skin);
    std::printf("  untimed: %d steps in %.3f s (incl. initialise)\n", warm, warm_s);
    std::printf("  timed:   %d steps in %.3f s  ->  %.3f M particle-steps/s, %.3f M bond-steps/s\n",
                steps, timed_s, rate * 1e-6, bond_rate * 1e-6);
    std::printf("  timed CPU time %.3f s (all threads; %.0f %% of wall x threads)\n", timed_cpu_s,
                100.0 * timed_cpu_s / (timed_s * engine.threads()));
    std::printf(
        "  platen force at end: top %.6g N, bottom %.6g N (z components, force of the balls on the "
        "platen)\n",
        top_f, bot_f);
    std::printf(
        "  contacts at end %zu (touching pairs incl. bonded ones, and platen contacts); verlet "
        "pairs %zu; "
        "rebuilds %lld (%lld timed)\n",
        d.contacts, engine.neighbors().pairs.size(), engine.neighbors().builds,
        engine.neighbors().builds - builds_warm);
    std::printf(
        "  energy at end: kinetic %.6e J, contact strain %.6e J, bond strain %.6e J, boundary work "
        "%.6e J, "
        "residual %.3e J\n",
        e.kinetic(), e.strain, e.bond_strain, e.boundary_work, e.residual());
    std::printf("  peak RSS (VmHWM, whole process): %.1f MB (RSS before the World: %.1f MB)\n",
                hwm / 1e6, rss_start / 1e6);
    std::printf(
        "RESULT code=fragdem problem=block N=%zu bonds=%zu bonds_end=%zu nwarm=%d warm_s=%.3f "
        "nsteps=%d "
        "timed_s=%.3f threads=%d cpu_s=%.3f topF=%.4g\n",
        n, nbonds, world.bonds.size(), warm, warm_s, steps, timed_s, engine.threads(), timed_cpu_s,
        top_f);

    if (!json_path.empty()) {
      nlohmann::json j;
      j["code"] = "fragdem";
      j["problem"] = "block";
      j["geometry"] = xyzr;
      j["particles"] = n;
      j["bonds"] = nbonds;
      j["bonds_end"] = world.bonds.size();
      j["threads"] = engine.threads();
      j["dt"] = engine.dt();
      j["skin"] = skin;
      j["contact_kn"] = contact_kn;
      j["platen_kn"] = platen_kn > 0 ? platen_kn : contact_kn;
      j["warm_steps"] = warm;
      j["timed_steps"] = steps;
      j["warm_s"] = warm_s;
      j["timed_s"] = timed_s;
      j["timed_cpu_s"] = timed_cpu_s;
      j["particle_steps_per_s"] = rate;
      j["bond_steps_per_s"] = bond_rate;
      j["top_force_N"] = top_f;
      j["bottom_force_N"] = bot_f;
      j["contacts_end"] = d.contacts;
      j["verlet_pairs_end"] = engine.neighbors().pairs.size();
      j["rebuilds_total"] = engine.neighbors().builds;
      j["kinetic_end_J"] = e.kinetic();
      j["bond_strain_end_J"] = e.bond_strain;
      j["contact_strain_end_J"] = e.strain;
      j["boundary_work_J"] = e.boundary_work;
      j["energy_residual_J"] = e.residual();
      j["peak_rss_bytes"] = hwm;
      j["rss_before_world_bytes"] = rss_start;
      std::ofstream out(json_path);
      out << j.dump(2) << "\n";
    }
  } catch (const std::exception& ex) {
    std::cerr << "fragdem_bench_block: " << ex.what() << "\n";
    return 1;
  }
  return 0;
}
