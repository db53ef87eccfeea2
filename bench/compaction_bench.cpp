// Wall time of the Potyondy & Cundall specimen compaction (lab/compacted_assembly.hpp) for the
// seed's mortar (sec. 6.3.2): R_min = 1 mm, R_max / R_min = 1.66, 35 % porosity, sigma0 =
// 1 % of UCS 61.42 MPa, rho = 2400 kg/m^3, a linear contact of stiffness k_n (default
// 1.5e8 N/m per contact, about 4 R E for E = 36.8 GPa).  The box has the proportions of the
// seed's 160 x 160 x 110 mm block, sized for --particles spheres.
//
//   fragdem_bench_compaction --particles 15000 --threads 1 [--json out.json]
//
// Prints one line per run: particles, threads, wall seconds, steps, the stage counts and the
// state reached (stresses, porosity, coordination, floaters).
#include <CLI/CLI.hpp>
#include <chrono>
#include <cmath>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <numbers>

#include "fragdem/lab/compacted_assembly.hpp"

int main(int argc, char** argv) {
  CLI::App app{"fragdem compaction benchmark"};
  long long particles = 15000;
  int threads = 1;
  std::uint64_t seed = 1;
  double kn = 1.5e8, stress = 0.6142e6, rmin = 1e-3;
  std::string json_path;
  int trace = 0;
  app.add_option("--particles", particles, "approximate particle count");
  app.add_option("--threads", threads);
  app.add_option("--seed", seed);
  app.add_option("--kn", kn, "contact normal stiffness k_n [N/m] (pair value)");
  app.add_option("--stress", stress, "isotropic stress sigma0 [Pa]");
  app.add_option("--rmin", rmin, "R_min [m]");
  app.add_option("--json", json_path, "write the result as JSON");
  app.add_option("--trace", trace, "print every N-th progress report (0: none)");
  CLI11_PARSE(app, argc, argv);

  fragdem::lab::CompactionSpec s;
  const double ratio = 1.66, n0 = 0.35;
  const double mean_cube =
      (std::pow(ratio * rmin, 4) - std::pow(rmin, 4)) / (4.0 * (ratio - 1.0) * rmin);
  const double volume =
      static_cast<double>(particles) * 4.0 / 3.0 * std::numbers::pi * mean_cube / (1.0 - n0);
  const double unit = std::cbrt(volume / (160.0 * 160.0 * 110.0));
  s.box_lo = fragdem::Vec3::Zero();
  s.box_hi = fragdem::Vec3(160.0 * unit, 160.0 * unit, 110.0 * unit);
  s.r_min = rmin;
  s.radius_ratio = ratio;
  s.porosity = n0;
  s.target_stress = stress;
  s.material.name = "mortar";
  s.material.law = fragdem::world::LawKind::kLinear;
  s.material.density = 2400;
  s.material.kn = 2.0 * kn;  // the series mixing rule halves a material's k for a pair
  s.material.ks = 2.0 * kn / 6.0;
  s.material.restitution = 1.0;
  s.seed = seed;
  s.threads = threads;
  long long reports = 0;
  if (trace > 0)
    s.progress = [&](const fragdem::lab::CompactionProgress& p) {
      if (reports++ % trace != 0) return;
      std::cerr << "stage=" << static_cast<int>(p.stage) << " steps=" << p.steps
                << " sigma=" << p.mean_stress << " worst=" << p.worst_wall_error
                << " ufr=" << p.unbalanced_ratio << " scale=" << p.radius_scale
                << " floaters=" << p.floaters << "\n";
    };

  const auto t0 = std::chrono::steady_clock::now();
  const auto r = fragdem::lab::compacted_assembly(s);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  double smin = r.wall_stress[0], smax = r.wall_stress[0];
  for (double v : r.wall_stress) {
    smin = std::min(smin, v);
    smax = std::max(smax, v);
  }
  std::cout << "particles=" << r.centres.size() << " threads=" << threads << " wall_s=" << wall
            << " steps=" << r.steps << " servo_steps=" << r.servo_steps
            << " cycles=" << r.scaling_cycles << " floater_rounds=" << r.floater_rounds
            << " converged=" << r.converged << " mean_stress=" << r.mean_stress
            << " wall_stress_min=" << smin << " wall_stress_max=" << smax
            << " porosity=" << r.porosity << " coordination=" << r.coordination
            << " floaters=" << r.floaters << " removed=" << r.removed_floaters
            << " ufr=" << r.unbalanced_ratio << " r_min=" << r.r_min << " us_per_particle_step="
            << 1e6 * wall / (static_cast<double>(r.steps) * r.centres.size()) << "\n";
  if (!json_path.empty()) {
    nlohmann::json j;
    j["particles"] = r.centres.size();
    j["threads"] = threads;
    j["wall_s"] = wall;
    j["steps"] = r.steps;
    j["servo_steps"] = r.servo_steps;
    j["scaling_cycles"] = r.scaling_cycles;
    j["floater_rounds"] = r.floater_rounds;
    j["converged"] = r.converged;
    j["wall_stress"] = r.wall_stress;
    j["porosity"] = r.porosity;
    j["coordination"] = r.coordination;
    j["floaters"] = r.floaters;
    j["removed_floaters"] = r.removed_floaters;
    std::ofstream(json_path) << j.dump(2) << "\n";
  }
  return r.converged ? 0 : 1;
}
