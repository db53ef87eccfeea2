// Verlet list: pairs within the skin, the skin/2 rebuild criterion, and history carried by
// stable id across rebuilds that reorder the particles.
#include <gtest/gtest.h>

#include "fragdem/neighbor/verlet_list.hpp"

namespace fragdem::neighbor {
namespace {

world::ParticleStore line_of_spheres(const std::vector<double>& xs, const std::vector<double>& rs) {
  world::ParticleStore p;
  for (std::size_t k = 0; k < xs.size(); ++k) {
    world::ParticleInit init;
    init.radius = rs[k];
    init.position = Vec3(xs[k], 0, 0);
    init.density = 1000;
    p.add(init);
  }
  return p;
}

bool listed(const VerletList& l, const world::ParticleStore& p, std::uint32_t id_a,
            std::uint32_t id_b) {
  for (std::size_t i = 0; i + 1 < l.pairs.offset.size(); ++i)
    for (std::uint32_t k = l.pairs.offset[i]; k < l.pairs.offset[i + 1]; ++k)
      if (pair_key(p.id[i], p.id[l.pairs.partner[k]]) == pair_key(id_a, id_b)) return true;
  return false;
}

TEST(VerletList, PairsWithinSkinAcrossRadiusRatio) {
  // A big sphere (R = 1) and small ones (R = 0.1) at gaps just inside / outside the skin.
  const double skin = 0.02;
  auto p = line_of_spheres({0.0, 1.1 + 0.019, -1.1 - 0.021, 5.0, 5.2 + 0.0199},
                           {1.0, 0.1, 0.1, 0.1, 0.1});
  VerletList l;
  l.skin = skin;
  l.rebuild(p, {}, false, 1);
  EXPECT_TRUE(listed(l, p, 0, 1));   // gap 0.019 < skin
  EXPECT_FALSE(listed(l, p, 0, 2));  // gap 0.021 > skin
  EXPECT_TRUE(listed(l, p, 3, 4));   // small-small, gap 0.0199
  EXPECT_EQ(l.pairs.size(), 2u);
}

TEST(VerletList, RebuildCriterionIsHalfTheSkin) {
  auto p = line_of_spheres({0.0, 3.0}, {1.0, 1.0});
  VerletList l;
  l.skin = 0.2;
  l.rebuild(p, {}, false, 1);
  p.x[0].x() += 0.099;
  EXPECT_FALSE(l.needs_rebuild(p, {}));
  p.x[0].x() += 0.002;
  EXPECT_TRUE(l.needs_rebuild(p, {}));
}

TEST(VerletList, HistoryFollowsStableIdsThroughSort) {
  // Insert in reverse spatial order so the sort permutes the slots.
  auto p = line_of_spheres({9.0, 6.0, 3.0, 0.0}, {1.0, 1.0, 1.0, 1.0});
  p.x[1].x() = 3.0 + 1.99;  // id 1 touches id 2
  VerletList l;
  l.skin = 0.1;
  l.rebuild(p, {}, false, 1);
  ASSERT_EQ(l.pairs.size(), 1u);
  Vec3::Map(l.pairs.history.of(0)) = Vec3(1e-6, 2e-6, 0);
  const auto before = p.id;
  l.rebuild(p, {}, true, 1);
  EXPECT_NE(p.id, before);  // the slots were reordered
  ASSERT_EQ(l.pairs.size(), 1u);
  EXPECT_EQ(l.pairs.history.shear(0), Vec3(1e-6, 2e-6, 0));
  EXPECT_TRUE(listed(l, p, 1, 2));
  EXPECT_EQ(p.slot_of(p.id[0]), 0u);
  // A pair that left the list loses its history; when it comes back it starts from zero.
  p.x[p.slot_of(1)].x() += 1.0;
  l.rebuild(p, {}, true, 1);
  EXPECT_EQ(l.pairs.size(), 0u);
  p.x[p.slot_of(1)].x() -= 1.0;
  l.rebuild(p, {}, true, 1);
  ASSERT_EQ(l.pairs.size(), 1u);
  EXPECT_EQ(l.pairs.history.shear(0), Vec3::Zero());
}

}  // namespace
}  // namespace fragdem::neighbor
