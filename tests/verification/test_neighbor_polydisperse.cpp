// Neighbour search with a 10:1 radius ratio: while the particles move, the Verlet pair list
// must contain every touching pair that a brute-force O(N^2) search finds, across many rebuilds
// and spatial sorts, and the engine must evaluate a force for each of them.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <random>
#include <vector>

#include "verification/packing.hpp"

namespace fragdem::verification {
namespace {

TEST(NeighborSearch, PolydisperseListHoldsEveryTouchingPair) {
  const double r_big = 1.0e-3, r_small = 1.0e-4, box = 8e-3;
  world::World w;
  w.materials = {hertz_material("soft", 1e5, 0.3, 1000, 0.3, 0.5),
                 hertz_material("wall", 1e5, 0.3, 1000, 0.3, 0.5)};
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Vec3> xs;
  std::vector<double> rs;
  auto fits = [&](const Vec3& x, double r, double min_gap) {
    for (int c = 0; c < 3; ++c)
      if (x[c] < r || x[c] > box - r) return false;
    for (std::size_t k = 0; k < xs.size(); ++k)
      if ((xs[k] - x).norm() < rs[k] + r + min_gap) return false;
    return true;
  };
  auto add = [&](const Vec3& x, double r, double speed) {
    world::ParticleInit p;
    p.radius = r;
    p.position = x;
    for (int c = 0; c < 3; ++c) p.velocity[c] = speed * (2 * u(rng) - 1);
    p.density = 1000;
    w.particles.add(p);
    xs.push_back(x);
    rs.push_back(r);
  };
  // 10 large spheres, then small ones: half seeded just touching a large one (overlap 2 % of
  // the small radius), the rest anywhere.  Random velocities make contacts form and break.
  while (xs.size() < 10) {
    const Vec3 x(box * u(rng), box * u(rng), box * u(rng));
    if (fits(x, r_big, 0.2e-3)) add(x, r_big, 0.03);
  }
  int tries = 0;
  while (xs.size() < 10 + 1500 && ++tries < 200000) {
    Vec3 x;
    if (xs.size() % 2 == 0) {
      const std::size_t big = static_cast<std::size_t>(u(rng) * 10) % 10;
      Vec3 dir(2 * u(rng) - 1, 2 * u(rng) - 1, 2 * u(rng) - 1);
      if (dir.norm() < 1e-3) continue;
      x = xs[big] + dir.normalized() * (r_big + 0.98 * r_small);
      // Allow exactly this one overlap.
      bool ok = true;
      for (int c = 0; c < 3; ++c) ok = ok && x[c] > r_small && x[c] < box - r_small;
      for (std::size_t k = 0; k < xs.size() && ok; ++k)
        if (k != big && (xs[k] - x).norm() < rs[k] + r_small) ok = false;
      if (ok) add(x, r_small, 0.1);
    } else {
      x = Vec3(box * u(rng), box * u(rng), box * u(rng));
      if (fits(x, r_small, 0.0)) add(x, r_small, 0.1);
    }
  }
  ASSERT_EQ(xs.size(), 1510u);
  for (int a = 0; a < 3; ++a)
    for (int side = 0; side < 2; ++side) {
      world::Wall wall;
      wall.point = Vec3::Zero();
      wall.point[a] = side ? box : 0.0;
      wall.normal = Vec3::Zero();
      wall.normal[a] = side ? -1.0 : 1.0;
      wall.material = 1;
      w.walls.push_back(wall);
    }
  engine::EngineOptions opt;
  opt.dt = 2e-6;
  opt.sort_every = 1;  // sort at every rebuild
  engine::Engine e(w, opt);
  e.initialise();
  auto& p = w.particles;
  const std::size_t n = p.size();
  long long checked = 0, big_small = 0, missing = 0, count_mismatch = 0;
  int sorts_seen = 0;
  std::vector<std::uint32_t> last_ids = p.id;
  std::vector<std::uint64_t> keys;
  for (int step = 0; step < 1500; ++step) {
    e.step();
    if (p.id != last_ids) ++sorts_seen, last_ids = p.id;
    if (step % 5 != 0) continue;
    const auto& pl = e.neighbors().pairs;
    keys.clear();
    for (std::size_t i = 0; i < n; ++i)
      for (std::uint32_t k = pl.offset[i]; k < pl.offset[i + 1]; ++k)
        keys.push_back(neighbor::pair_key(p.id[i], p.id[pl.partner[k]]));
    std::sort(keys.begin(), keys.end());
    EXPECT_EQ(std::adjacent_find(keys.begin(), keys.end()), keys.end()) << "duplicate pair";
    std::size_t touching = 0;
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = i + 1; j < n; ++j) {
        const double rsum = p.radius[i] + p.radius[j];
        if ((p.x[i] - p.x[j]).squaredNorm() >= rsum * rsum) continue;
        ++touching;
        ++checked;
        if (std::max(p.radius[i], p.radius[j]) > 5 * std::min(p.radius[i], p.radius[j]))
          ++big_small;
        if (!std::binary_search(keys.begin(), keys.end(), neighbor::pair_key(p.id[i], p.id[j])))
          ++missing;
      }
    for (std::size_t i = 0; i < n; ++i)
      for (const auto& wall : w.walls)
        if (auto g = wall.probe(p.x[i], p.radius[i], 0.0); g && g->overlap > 0) ++touching;
    if (touching != e.diagnostics().contacts) ++count_mismatch;
  }
  std::printf(
      "[neighbor] %zu spheres (R 1 mm and 0.1 mm), %lld rebuilds, %d reorders; touching pairs "
      "checked %lld"
      " (large-small %lld), missing %lld, contact-count mismatches %lld\n",
      n, e.neighbors().builds, sorts_seen, checked, big_small, missing, count_mismatch);
  EXPECT_EQ(missing, 0);
  EXPECT_EQ(count_mismatch, 0);
  EXPECT_GE(e.neighbors().builds, 5);
  EXPECT_GE(sorts_seen, 3);
  EXPECT_GT(big_small, 1000);  // the test saw many 10:1 contacts
}

}  // namespace
}  // namespace fragdem::verification
