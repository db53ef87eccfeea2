// Flaw rules of seed sec. 3.4 checked against their definitions: exact removed counts, the
// touching rule for n <= 10, the n-nearest rule for n > 10, reproducibility, and errors.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>
#include <vector>

#include "fragdem/genesis/flaws.hpp"
#include "fragdem/genesis/hcp_cluster.hpp"

namespace fragdem::genesis {
namespace {

constexpr double kR = 1e-5;

const std::vector<Vec3>& cluster() {  // ~2,100 balls, mixed interior and surface balls
  static const std::vector<Vec3> x =
      hcp_cluster({.ball_radius = kR, .diameter = 30 * kR, .layer_angle = 0.3, .flatten = 0.05});
  return x;
}

bool touches(const Vec3& a, const Vec3& b) { return (a - b).norm() <= 2 * kR * (1 + 1e-6); }

void expect_sorted_unique_in_range(const std::vector<std::uint32_t>& v, std::size_t n) {
  EXPECT_TRUE(std::adjacent_find(v.begin(), v.end(), std::greater_equal<>()) == v.end());
  if (!v.empty()) {
    EXPECT_LT(v.back(), n);
  }
}

TEST(GenesisFlaws, PorosityRemovesExactlyRoundedCount) {
  const auto& x = cluster();
  for (double p : {0.0, 0.1, 0.3, 0.55555}) {
    const FlawResult f = make_flaws(x, kR, PorosityFlaws{p}, 7);
    EXPECT_EQ(f.removed.size(), static_cast<std::size_t>(std::llround(p * x.size())));
    EXPECT_DOUBLE_EQ(f.porosity, static_cast<double>(f.removed.size()) / x.size());
    expect_sorted_unique_in_range(f.removed, x.size());
  }
}

TEST(GenesisFlaws, PorosityIsSeededAndSpreadOverAllBalls) {
  const auto& x = cluster();
  const auto a = make_flaws(x, kR, PorosityFlaws{0.1}, 1);
  EXPECT_EQ(a.removed, make_flaws(x, kR, PorosityFlaws{0.1}, 1).removed);
  EXPECT_NE(a.removed, make_flaws(x, kR, PorosityFlaws{0.1}, 2).removed);
  // Uniform choice: over 60 seeds at p = 0.3 every one of 40 balls is hit about 18 times
  // (binomial, sd ~3.5); a rule biased to some indices would leave others untouched.
  const std::vector<Vec3> few(x.begin(), x.begin() + 40);
  std::vector<int> hits(few.size(), 0);
  for (std::uint64_t seed = 0; seed < 60; ++seed) {
    for (auto i : make_flaws(few, kR, PorosityFlaws{0.3}, seed).removed) ++hits[i];
  }
  for (int h : hits) {
    EXPECT_GE(h, 4);
    EXPECT_LE(h, 34);
  }
}

// The balls of a single flaw obey the n <= 10 rule around some centre c among them: the others
// all touch c, or, when c had fewer than n - 1 touching balls, all of those are taken.
bool obeys_touching_rule(const std::vector<Vec3>& x, const std::vector<std::uint32_t>& flaw) {
  const std::set<std::uint32_t> in(flaw.begin(), flaw.end());
  for (auto c : flaw) {
    std::vector<std::uint32_t> touching;
    for (std::uint32_t j = 0; j < x.size(); ++j) {
      if (j != c && touches(x[j], x[c])) touching.push_back(j);
    }
    const bool all_touch = std::all_of(flaw.begin(), flaw.end(),
                                       [&](auto j) { return j == c || touches(x[j], x[c]); });
    const bool all_taken =
        std::all_of(touching.begin(), touching.end(), [&](auto j) { return in.count(j) > 0; });
    if (touching.size() + 1 >= flaw.size() ? all_touch : all_taken) return true;
  }
  return false;
}

TEST(GenesisFlaws, SmallFlawsAreBallsTouchingTheCentre) {
  const auto& x = cluster();
  for (int n : {1, 2, 3, 5, 10}) {
    for (std::uint64_t seed = 0; seed < 10; ++seed) {
      const auto f = make_flaws(x, kR, ClusteredFlaws{1, n}, seed);
      ASSERT_EQ(f.removed.size(), static_cast<std::size_t>(n));
      EXPECT_TRUE(obeys_touching_rule(x, f.removed)) << "n = " << n << ", seed " << seed;
    }
  }
}

TEST(GenesisFlaws, ManySmallFlawsStayConnected) {
  const auto& x = cluster();
  const auto f = make_flaws(x, kR, ClusteredFlaws{40, 3}, 11);
  ASSERT_EQ(f.removed.size(), 120u);
  expect_sorted_unique_in_range(f.removed, x.size());
  // Every ball of a connected flaw of 3 touches another removed ball.
  for (auto i : f.removed) {
    EXPECT_TRUE(std::any_of(f.removed.begin(), f.removed.end(),
                            [&](auto j) { return j != i && touches(x[i], x[j]); }));
  }
}

// The n balls nearest x[c], by squared distance and then index, found by sorting all of them.
std::vector<std::uint32_t> nearest_by_sorting(const std::vector<Vec3>& x, std::uint32_t c,
                                              std::size_t n) {
  std::vector<std::uint32_t> idx(x.size());
  for (std::uint32_t i = 0; i < x.size(); ++i) idx[i] = i;
  std::stable_sort(idx.begin(), idx.end(), [&](auto a, auto b) {
    return (x[a] - x[c]).squaredNorm() < (x[b] - x[c]).squaredNorm();
  });
  idx.resize(n);
  std::sort(idx.begin(), idx.end());
  return idx;
}

TEST(GenesisFlaws, LargeFlawIsTheNearestBallsToItsCentre) {
  const auto& x = cluster();
  for (int n : {11, 30, 100}) {
    for (std::uint64_t seed = 0; seed < 5; ++seed) {
      const auto f = make_flaws(x, kR, ClusteredFlaws{1, n}, seed);
      ASSERT_EQ(f.removed.size(), static_cast<std::size_t>(n));
      const bool some_centre = std::any_of(f.removed.begin(), f.removed.end(), [&](auto c) {
        return nearest_by_sorting(x, c, n) == f.removed;
      });
      EXPECT_TRUE(some_centre) << "n = " << n << ", seed " << seed;
    }
  }
}

TEST(GenesisFlaws, TotalRemovedIsCountTimesSizeAndSeeded) {
  const auto& x = cluster();
  for (auto [count, n] :
       {std::pair{50, 1}, std::pair{60, 4}, std::pair{20, 15}, std::pair{9, 100}}) {
    const auto f = make_flaws(x, kR, ClusteredFlaws{count, n}, 3);
    EXPECT_EQ(f.removed.size(), static_cast<std::size_t>(count * n));
    EXPECT_DOUBLE_EQ(f.porosity, static_cast<double>(count * n) / x.size());
    expect_sorted_unique_in_range(f.removed, x.size());
    EXPECT_EQ(f.removed, make_flaws(x, kR, ClusteredFlaws{count, n}, 3).removed);
    EXPECT_NE(f.removed, make_flaws(x, kR, ClusteredFlaws{count, n}, 4).removed);
  }
  // Asking for every ball is possible and removes them all.
  const auto all = make_flaws(x, kR, ClusteredFlaws{static_cast<int>(x.size()), 1}, 5);
  EXPECT_EQ(all.removed.size(), x.size());
}

TEST(GenesisFlaws, SeedFlawCountsFitTheSeedCluster) {
  // Seed sec. 3.4.2: up to N3 = 1960 flaws of 3 balls in the 0.729 mm cluster.
  const auto x = hcp_cluster({.ball_radius = 0.014e-3, .diameter = 0.729e-3, .flatten = 0.05});
  const auto f = make_flaws(x, 0.014e-3, ClusteredFlaws{1960, 3}, 42);
  EXPECT_EQ(f.removed.size(), 5880u);
}

TEST(GenesisFlaws, ImpossibleRequestsThrow) {
  const auto& x = cluster();
  const int n = static_cast<int>(x.size());
  EXPECT_THROW(make_flaws(x, kR, PorosityFlaws{1.0}, 0), std::invalid_argument);
  EXPECT_THROW(make_flaws(x, kR, PorosityFlaws{-0.01}, 0), std::invalid_argument);
  EXPECT_THROW(make_flaws(x, kR, PorosityFlaws{std::nan("")}, 0), std::invalid_argument);
  EXPECT_THROW(make_flaws(x, kR, ClusteredFlaws{n + 1, 1}, 0), std::invalid_argument);
  EXPECT_THROW(make_flaws(x, kR, ClusteredFlaws{n / 10 + 1, 10}, 0), std::invalid_argument);
  EXPECT_THROW(make_flaws(x, kR, ClusteredFlaws{1, 0}, 0), std::invalid_argument);
  EXPECT_THROW(make_flaws(x, kR, ClusteredFlaws{-1, 1}, 0), std::invalid_argument);
  EXPECT_THROW(make_flaws(x, 0.0, ClusteredFlaws{1, 1}, 0), std::invalid_argument);
}

TEST(GenesisFlaws, RemoveIndicesKeepsTheRestInOrder) {
  const std::vector<Vec3> x{Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(2, 0, 0), Vec3(3, 0, 0)};
  const std::vector<std::uint32_t> removed{0, 2};
  const auto kept = remove_indices(x, removed);
  ASSERT_EQ(kept.size(), 2u);
  EXPECT_EQ(kept[0], x[1]);
  EXPECT_EQ(kept[1], x[3]);
  const std::vector<std::uint32_t> unsorted{2, 0}, out_of_range{4};
  EXPECT_THROW(remove_indices(x, unsorted), std::invalid_argument);
  EXPECT_THROW(remove_indices(x, out_of_range), std::invalid_argument);
}

}  // namespace
}  // namespace fragdem::genesis
