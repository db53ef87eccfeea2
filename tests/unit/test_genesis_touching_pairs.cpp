// touching_pairs (cell hash) against an O(N^2) brute force.
#include <gtest/gtest.h>

#include <random>
#include <stdexcept>
#include <utility>
#include <vector>

#include "fragdem/genesis/hcp_cluster.hpp"
#include "fragdem/genesis/touching_pairs.hpp"

namespace fragdem::genesis {
namespace {

using Pairs = std::vector<std::pair<std::uint32_t, std::uint32_t>>;

Pairs brute_force(const std::vector<Vec3>& x, const std::vector<double>& r, double gap) {
  Pairs out;
  for (std::uint32_t i = 0; i < x.size(); ++i) {
    for (std::uint32_t j = i + 1; j < x.size(); ++j) {
      if ((x[i] - x[j]).norm() <= r[i] + r[j] + gap) out.emplace_back(i, j);
    }
  }
  return out;
}

TEST(GenesisTouchingPairs, MatchesBruteForceOnPolydisperseSet) {
  std::mt19937_64 rng(20240611);
  std::uniform_real_distribution<double> pos(-10.0, 10.0), rad(0.2, 1.0);
  for (double gap : {0.0, 0.05, 0.5}) {
    std::vector<Vec3> x;
    std::vector<double> r;
    for (int i = 0; i < 1500; ++i) {
      x.emplace_back(pos(rng), pos(rng), 0.5 * pos(rng));  // a flat box: unequal grid dims
      r.push_back(rad(rng));
    }
    r[7] = 4.0;  // one large sphere sets the cell size for all
    const Pairs expected = brute_force(x, r, gap);
    const Pairs got = touching_pairs(x, r, gap);
    EXPECT_GT(expected.size(), 100u);
    EXPECT_EQ(got, expected) << "gap " << gap;
  }
}

TEST(GenesisTouchingPairs, FarFlungSetAndEdgeCases) {
  // A point far away would make a naive grid enormous; the cap keeps it O(N) and still exact.
  std::vector<Vec3> x{Vec3(0, 0, 0), Vec3(1.9, 0, 0), Vec3(0, 2.1, 0), Vec3(1e6, 1e6, 1e6),
                      Vec3(1e6 + 1.5, 1e6, 1e6)};
  std::vector<double> r(x.size(), 1.0);
  EXPECT_EQ(touching_pairs(x, r, 0.0), brute_force(x, r, 0.0));
  EXPECT_EQ(touching_pairs(x, r, 0.2), brute_force(x, r, 0.2));
  EXPECT_TRUE(touching_pairs({}, {}, 0.1).empty());
  const std::vector<double> short_r(2, 1.0);
  EXPECT_THROW(touching_pairs(x, short_r, 0.0), std::invalid_argument);
  r[1] = -1.0;
  EXPECT_THROW(touching_pairs(x, r, 0.0), std::invalid_argument);
}

TEST(GenesisTouchingPairs, SeedClusterHasOverSixtyThousandBonds) {
  // Seed sec. 3.3.1: in the 0.729 mm cluster "the total number of bonds exceeded 60,000";
  // bonds join touching balls, at most 6 per ball (12 neighbours, each pair counted once).
  const double r = 0.014e-3;
  const auto x = hcp_cluster({.ball_radius = r, .diameter = 0.729e-3, .flatten = 0.05});
  const std::vector<double> radii(x.size(), r);
  const auto bonds = touching_pairs(x, radii, 1e-6 * r);
  EXPECT_GT(bonds.size(), 60000u);
  EXPECT_LT(bonds.size(), 6 * x.size());
}

}  // namespace
}  // namespace fragdem::genesis
