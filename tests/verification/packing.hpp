// Many-sphere Worlds for the verification tests: spheres on a jittered lattice in an open box
// of plane walls (floor z = 0, four sides), with reproducible random radii and velocities.
#pragma once
#include <random>
#include <vector>

#include "fragdem/world/world.hpp"
#include "verification/contact_harness.hpp"

namespace fragdem::verification {

struct BoxPackingSpec {
  int nx = 8, ny = 8, nz = 8;             // lattice sites
  double r_min = 0.8e-3, r_max = 1.0e-3;  // uniform radii [m]
  double spacing = 2.2e-3;                // lattice pitch [m]; < 2 r gives initial overlaps
  double jitter = 0.05e-3;                // random offset of each site, per axis [m]
  double speed = 0.0;                     // random velocity components in [-speed, speed] [m/s]
  double spin = 0.0;                      // random angular velocity components [rad/s]
  unsigned seed = 1;
  // Materials (index 0 particles, 1 floor, 2 side walls).
  world::Material particle = hertz_material("grain", 1e7, 0.3, 2500, 0.5, 0.3);
  world::Material floor = hertz_material("floor", 1e7, 0.3, 2500, 0.5, 0.3);
  world::Material side = hertz_material("side", 1e7, 0.3, 2500, 0.0, 0.3);
};

// Sites in x-fastest order; particle k of the result sits at site k.
inline std::vector<world::ParticleInit> box_particles(const BoxPackingSpec& s) {
  std::mt19937_64 rng(s.seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<world::ParticleInit> out;
  for (int k = 0; k < s.nz; ++k)
    for (int j = 0; j < s.ny; ++j)
      for (int i = 0; i < s.nx; ++i) {
        world::ParticleInit p;
        p.radius = s.r_min + (s.r_max - s.r_min) * u(rng);
        p.position = Vec3((i + 0.5) * s.spacing, (j + 0.5) * s.spacing, (k + 0.5) * s.spacing);
        for (int c = 0; c < 3; ++c) p.position[c] += s.jitter * (2 * u(rng) - 1);
        for (int c = 0; c < 3; ++c) p.velocity[c] = s.speed * (2 * u(rng) - 1);
        for (int c = 0; c < 3; ++c) p.angular_velocity[c] = s.spin * (2 * u(rng) - 1);
        p.material = 0;
        p.density = s.particle.density;
        out.push_back(p);
      }
  return out;
}

inline void add_box_walls(world::World& w, const BoxPackingSpec& s) {
  const double lx = s.nx * s.spacing, ly = s.ny * s.spacing;
  auto plane = [&](const char* name, Vec3 point, Vec3 normal, int material) {
    world::Wall wall;
    wall.name = name;
    wall.point = point;
    wall.start_point = point;
    wall.normal = normal;
    wall.material = material;
    w.walls.push_back(wall);
  };
  plane("floor", Vec3::Zero(), Vec3(0, 0, 1), 1);
  plane("x0", Vec3::Zero(), Vec3(1, 0, 0), 2);
  plane("x1", Vec3(lx, 0, 0), Vec3(-1, 0, 0), 2);
  plane("y0", Vec3::Zero(), Vec3(0, 1, 0), 2);
  plane("y1", Vec3(0, ly, 0), Vec3(0, -1, 0), 2);
}

// The World with particles inserted in the order `order` (order[k] = site of the k-th insert;
// empty: natural order).  ids[site] receives the stable id of the sphere at each site.
inline world::World make_box_packing(const BoxPackingSpec& s,
                                     const std::vector<std::size_t>& order = {},
                                     std::vector<std::uint32_t>* ids = nullptr) {
  world::World w;
  w.materials = {s.particle, s.floor, s.side};
  const auto sites = box_particles(s);
  if (ids) ids->assign(sites.size(), 0);
  for (std::size_t k = 0; k < sites.size(); ++k) {
    const std::size_t site = order.empty() ? k : order[k];
    const auto id = w.particles.add(sites[site]);
    if (ids) (*ids)[site] = id;
  }
  add_box_walls(w, s);
  return w;
}

}  // namespace fragdem::verification
