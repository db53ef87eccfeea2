// history.csv columns: the SCENARIO.md contract in order, wall and probe columns, and a row
// that reads the ledger, the walls and probes through their stable ids.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "fragdem/io/history_columns.hpp"

using fragdem::Vec3;
namespace io = fragdem::io;
namespace world = fragdem::world;
namespace engine = fragdem::engine;

namespace {

world::World small_world() {
  world::World w;
  for (int k = 0; k < 3; ++k) {
    world::ParticleInit p;
    p.radius = 1e-3;
    p.position = Vec3(k, 10 + k, 20 + k);
    p.velocity = Vec3(0.1 * k, 0, 0);
    p.density = 1000;
    w.particles.add(p);
  }
  w.walls.resize(2);
  w.walls[0].name = "floor";
  w.walls[1].name = "top";
  w.walls[1].point = Vec3(0, 0, 1);
  w.walls[1].start_point = Vec3(0, 0, 1.5);
  w.walls[1].force = Vec3(1, 2, 3);
  w.time = 2.5e-4;
  w.step = 1234567;
  return w;
}

}  // namespace

TEST(HistoryColumns, ContractColumnsComeFirstInOrder) {
  // The names and order of SCENARIO.md, "Outputs in DIR" (spelled out here on purpose).
  const std::vector<std::string> contract = {"time",
                                             "step",
                                             "dt",
                                             "particles",
                                             "contacts",
                                             "bonds",
                                             "kinetic_energy",
                                             "strain_energy",
                                             "friction_dissipated",
                                             "damping_dissipated",
                                             "boundary_work",
                                             "gravity_work",
                                             "energy_residual",
                                             "unbalanced_force_ratio"};
  const world::World w = small_world();
  const std::vector<int> probes = {2, 0};
  const auto cols = io::history_columns(w, probes);
  ASSERT_EQ(cols.size(), 14u + 10u + 2u * 6u + 2u * 12u);
  for (std::size_t k = 0; k < contract.size(); ++k) EXPECT_EQ(cols[k], contract[k]) << k;
  EXPECT_EQ(cols[14], "kinetic_translational");
  EXPECT_EQ(cols[17], "local_damping_dissipated");
  EXPECT_EQ(cols[18], "bond_strain_energy");
  EXPECT_EQ(cols[19], "bond_breakage_energy");
  EXPECT_EQ(cols[20], "bonds_broken");
  EXPECT_EQ(cols[21], "spring_stiffening_energy");
  EXPECT_EQ(cols[22], "mass_scaling_energy");
  EXPECT_EQ(cols[23], "rolling_dissipated");
  EXPECT_EQ(cols[24], "wall.floor.fx");
  EXPECT_EQ(cols[29], "wall.floor.uz");
  EXPECT_EQ(cols[30], "wall.top.fx");
  EXPECT_EQ(cols[36], "p2.x");
  EXPECT_EQ(cols[45], "p2.fx");
  EXPECT_EQ(cols[48], "p0.x");
  EXPECT_EQ(cols.back(), "p0.fz");
}

TEST(HistoryColumns, RowFollowsTheColumns) {
  world::World w = small_world();
  engine::Engine eng(w, engine::EngineOptions{});
  eng.set_dt(1e-8);
  auto& e = eng.energy_mutable();
  e.kinetic_translational = 1.0;
  e.kinetic_rotational = 0.25;
  e.strain = 0.5;
  e.friction = 0.125;
  e.viscous = 0.0625;
  e.local_damping = 0.03125;
  e.boundary_work = 2.0;
  e.spring_stiffening = 0.015625;
  e.mass_scaling = -0.0078125;
  e.rolling = 0.0029296875;
  e.initial = 0.5;
  // Reverse the storage order: probes must still find their particles by stable id.
  const std::vector<std::uint32_t> order = {2, 1, 0};
  w.particles.permute(order);
  w.particles.f_contact[w.particles.slot_of(2)] = Vec3(7, 8, 9);

  const std::vector<int> probes = {2, 5};  // 5 does not exist: NaN
  const auto cols = io::history_columns(w, probes);
  const auto row = io::history_row(w, eng, probes);
  ASSERT_EQ(row.size(), cols.size());
  auto at = [&](const std::string& name) {
    const auto k = std::find(cols.begin(), cols.end(), name) - cols.begin();
    return row.at(static_cast<std::size_t>(k));
  };
  EXPECT_EQ(at("time"), 2.5e-4);
  EXPECT_EQ(at("step"), 1234567);
  EXPECT_EQ(at("dt"), 1e-8);
  EXPECT_EQ(at("particles"), 3);
  EXPECT_EQ(at("bonds"), 0);
  EXPECT_EQ(at("kinetic_energy"), 1.25);
  EXPECT_EQ(at("damping_dissipated"), 0.09375);
  EXPECT_DOUBLE_EQ(at("energy_residual"), e.residual());
  // The two input terms of the ledger enter the residual (energy_ledger.hpp).
  EXPECT_DOUBLE_EQ(e.residual(), 2.0 + 0.015625 - 0.0078125 + 0.5 -
                                     (1.25 + 0.5 + 0.125 + 0.0029296875 + 0.09375));
  EXPECT_EQ(at("rolling_dissipated"), 0.0029296875);
  EXPECT_EQ(at("spring_stiffening_energy"), 0.015625);
  EXPECT_EQ(at("mass_scaling_energy"), -0.0078125);
  EXPECT_EQ(at("kinetic_rotational"), 0.25);
  EXPECT_EQ(at("wall.top.fy"), 2);
  EXPECT_EQ(at("wall.top.uz"), -0.5);
  EXPECT_EQ(at("p2.x"), 2);
  EXPECT_EQ(at("p2.z"), 22);
  EXPECT_EQ(at("p2.vx"), 0.2);
  EXPECT_EQ(at("p2.fz"), 9);
  EXPECT_TRUE(std::isnan(at("p5.x")));
  EXPECT_TRUE(std::isnan(at("p5.fz")));
}
