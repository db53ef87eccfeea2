// ITZ bonds and voids: zones against an independent classification, alpha keeps 80 % of the
// interface bonds and nothing else is touched; voids delete mortar spheres to the target volume.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "fragdem/core/random.hpp"
#include "fragdem/genesis/itz_bonds.hpp"
#include "fragdem/genesis/void_spheres.hpp"

namespace fragdem::genesis {

namespace {

struct Sample {
  std::vector<std::int32_t> label;
  std::vector<double> r;
  std::vector<std::uint32_t> a, b;
};

Sample sample() {
  Sample s;
  auto rng = fragdem::random_stream(3, "itz test");
  for (int i = 0; i < 5000; ++i) {
    const double u = fragdem::uniform01(rng);
    s.label.push_back(u < 0.55 ? -1 : static_cast<std::int32_t>(8 * (u - 0.55) / 0.45));
    s.r.push_back(0.5e-3 + 0.33e-3 * fragdem::uniform01(rng));
  }
  for (int j = 0; j < 30000; ++j) {
    const auto i = static_cast<std::uint32_t>(fragdem::uniform01(rng) * 5000);
    // Mostly near neighbours, so that inner bonds exist in numbers.
    const auto k =
        static_cast<std::uint32_t>(std::min(4999.0, i + 1 + 3 * fragdem::uniform01(rng)));
    s.a.push_back(i);
    s.b.push_back(k == i ? (i + 1) % 5000 : k);
  }
  for (std::size_t i = 0; i + 3 < s.label.size(); i += 4)
    s.label[i + 1] = s.label[i];  // same-aggregate pairs
  return s;
}

}  // namespace

TEST(AggregateItz, KeepsAlphaOfInterfaceBondsOnly) {
  const Sample s = sample();
  const ItzBonds itz = itz_bonds(s.a, s.b, s.label, 0.8, 17);
  std::size_t mortar = 0, inner = 0, interface = 0, kept = 0, agg_agg = 0;
  for (std::size_t j = 0; j < s.a.size(); ++j) {
    const auto la = s.label[s.a[j]], lb = s.label[s.b[j]];
    const BondZone expected = (la < 0 && lb < 0) ? BondZone::kMortar
                              : la == lb         ? BondZone::kAggregate
                                                 : BondZone::kInterface;
    ASSERT_EQ(itz.zone[j], expected) << j;
    if (expected == BondZone::kMortar) ++mortar;
    if (expected == BondZone::kAggregate) ++inner;
    if (expected == BondZone::kInterface) {
      ++interface;
      kept += itz.keep[j];
      if (la >= 0 && lb >= 0) ++agg_agg;
    } else {
      ASSERT_EQ(itz.keep[j], 1) << "a mortar or inner bond was removed";
    }
  }
  EXPECT_GT(inner, 1000u);
  EXPECT_GT(interface, 5000u);
  EXPECT_EQ(itz.mortar, mortar);
  EXPECT_EQ(itz.aggregate, inner);
  EXPECT_EQ(itz.interface, interface);
  EXPECT_EQ(itz.interface_between_aggregates, agg_agg);
  EXPECT_EQ(itz.interface_kept, kept);
  EXPECT_NEAR(static_cast<double>(kept) / interface, 0.8, 0.02);
  EXPECT_LE(std::abs(static_cast<double>(kept) - 0.8 * interface), 0.5);  // exact subset

  const ItzBonds other = itz_bonds(s.a, s.b, s.label, 0.8, 18);
  EXPECT_EQ(other.interface_kept, kept);
  EXPECT_NE(other.keep, itz.keep);  // another seed, other gaps
  EXPECT_EQ(itz_bonds(s.a, s.b, s.label, 0.8, 17).keep, itz.keep);
  EXPECT_EQ(itz_bonds(s.a, s.b, s.label, 1.0, 1).interface_kept, interface);
  EXPECT_EQ(itz_bonds(s.a, s.b, s.label, 0.0, 1).interface_kept, 0u);
  EXPECT_THROW(itz_bonds(s.a, s.b, s.label, 1.2, 1), std::invalid_argument);
  std::vector<std::uint32_t> bad = s.b;
  bad[7] = 5000;
  EXPECT_THROW(itz_bonds(s.a, bad, s.label, 0.8, 1), std::invalid_argument);
}

TEST(AggregateItz, VoidsDeleteTheTargetVolumeOfMortar) {
  const Sample s = sample();
  double total = 0, vmax = 0;
  for (double r : s.r) {
    const double v = 4.0 / 3.0 * std::numbers::pi * r * r * r;
    total += v;
    vmax = std::max(vmax, v);
  }
  const double target = 0.04 * total / 0.65;  // 4 % of a specimen packed at 65 % solid
  const VoidSpheres v = void_spheres(s.r, s.label, target, 23);
  double deleted = 0;
  for (const auto i : v.deleted) {
    ASSERT_LT(s.label[i], 0) << "an aggregate sphere was deleted";
    ASSERT_EQ(v.is_deleted[i], 1);
    deleted += 4.0 / 3.0 * std::numbers::pi * std::pow(s.r[i], 3);
  }
  std::size_t flagged = 0;
  for (auto f : v.is_deleted) flagged += f;
  EXPECT_EQ(flagged, v.deleted.size());
  EXPECT_NEAR(deleted, v.deleted_volume, 1e-18);
  EXPECT_LE(std::abs(deleted - target), vmax);
  EXPECT_LE(std::abs(deleted - target), 0.5 * vmax);  // the nearer of the two stopping points
  EXPECT_EQ(void_spheres(s.r, s.label, target, 23).deleted, v.deleted);
  EXPECT_TRUE(void_spheres(s.r, s.label, 0, 23).deleted.empty());
  EXPECT_THROW(void_spheres(s.r, s.label, total, 23), std::runtime_error);
}

// A void clearance (lab/concrete_aggregates.cpp) spares the flagged spheres: the target is met from
// the others alone, to half a sphere as without it.
TEST(AggregateItz, VoidsSpareTheFlaggedSpheres) {
  const Sample s = sample();
  double total = 0, vmax = 0;
  std::vector<std::uint8_t> spared(s.r.size(), 0);
  for (std::size_t i = 0; i < s.r.size(); ++i) {
    const double v = 4.0 / 3.0 * std::numbers::pi * std::pow(s.r[i], 3);
    total += v;
    vmax = std::max(vmax, v);
    spared[i] = i % 3 == 0;  // a third of the spheres, mortar among them
  }
  const double target = 0.04 * total / 0.65;
  const VoidSpheres v = void_spheres(s.r, s.label, target, 23, spared);
  double deleted = 0;
  for (const auto i : v.deleted) {
    ASSERT_EQ(spared[i], 0) << "a spared sphere was deleted";
    ASSERT_LT(s.label[i], 0);
    deleted += 4.0 / 3.0 * std::numbers::pi * std::pow(s.r[i], 3);
  }
  EXPECT_LE(std::abs(deleted - target), 0.5 * vmax);
  EXPECT_NE(v.deleted, void_spheres(s.r, s.label, target, 23).deleted);
  // Nothing spared draws as with no flags at all.
  const std::vector<std::uint8_t> none(s.r.size(), 0);
  EXPECT_EQ(void_spheres(s.r, s.label, target, 23, none).deleted,
            void_spheres(s.r, s.label, target, 23).deleted);
  std::vector<std::uint8_t> all_mortar(s.r.size(), 0);
  for (std::size_t i = 0; i < s.r.size(); ++i) all_mortar[i] = s.label[i] < 0;
  EXPECT_THROW(void_spheres(s.r, s.label, target, 23, all_mortar), std::runtime_error);
  EXPECT_THROW(void_spheres(s.r, s.label, target, 23, std::vector<std::uint8_t>(3, 0)),
               std::invalid_argument);
}

}  // namespace fragdem::genesis
