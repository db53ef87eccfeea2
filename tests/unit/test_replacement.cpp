// replace_grains (breakage/replacement.hpp): the World edit of one replacement event, checked
// against what the model promises independently of how it is coded: rigid-body velocities,
// generation + 1, mass retained = volume ratio (or all of it), the template's bonds inside each
// fragment only, the grain's own bonds removed, ids of untouched particles kept.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "fragdem/breakage/replacement.hpp"

namespace fragdem::breakage {

namespace {

world::BondParams unit_bond(double ra, double rb) {
  world::BondParams b;
  b.radius = std::min(ra, rb);
  b.kn = b.ks = 1e12;
  b.tensile_strength = b.shear_strength = 1e6;
  return b;
}

world::World one_grain(const Vec3& v, const Vec3& w) {
  world::World world;
  world::ParticleInit g;
  g.radius = 1e-3;
  g.density = 2000;
  g.position = {1e-3, 2e-3, 3e-3};
  g.velocity = v;
  g.angular_velocity = w;
  world.particles.add(g);
  return world;
}

ReplacementRequest request_for(std::uint32_t id, const Vec3& normal, const Vec3& axis) {
  ReplacementRequest rq;
  rq.id = id;
  rq.plane.normal = normal.normalized();
  rq.plane.axis = axis.normalized();
  rq.stress = 2e6;
  rq.strength = 1e6;
  return rq;
}

double mass_of(const world::World& w) {
  double m = 0;
  for (double x : w.particles.mass) m += x;
  return m;
}

}  // namespace

TEST(Replacement, FragmentsInheritTheRigidMotionAndGenerationPlusOne) {
  const Vec3 v(0.1, -0.2, 0.3), w(50, -20, 10);
  auto world = one_grain(v, w);
  const Vec3 x0 = world.particles.x[0];
  const double m0 = world.particles.mass[0];
  ReplacementOptions opt;
  opt.fragments = &fragment_template(TemplateKind::kHybrid17);
  opt.make_bond = unit_bond;
  std::int32_t next_cluster = 7;
  const auto rq = request_for(0, {0, 1, 1}, {1, 0, 0});
  const auto ev = replace_grains(world, std::span(&rq, 1), opt, next_cluster);
  ASSERT_EQ(ev.size(), 1u);
  const auto& p = world.particles;
  ASSERT_EQ(p.size(), 34u);
  EXPECT_EQ(next_cluster, 9);  // two bonded fragments, two new cluster ids
  Vec3 momentum = Vec3::Zero();
  for (std::size_t i = 0; i < p.size(); ++i) {
    EXPECT_LT((p.v[i] - (v + w.cross(p.x[i] - x0))).norm(), 1e-12);
    EXPECT_LT((p.w[i] - w).norm(), 1e-12);
    EXPECT_EQ(p.generation[i], 1);
    EXPECT_TRUE(p.cluster[i] == 7 || p.cluster[i] == 8);
    momentum += p.mass[i] * p.v[i];
  }
  const double ratio = fragment_template(TemplateKind::kHybrid17).volume_ratio;
  EXPECT_NEAR(mass_of(world), ratio * m0, 1e-12 * m0);
  EXPECT_NEAR(ev[0].mass_lost, (1 - ratio) * m0, 1e-12 * m0);
  // The template is symmetric about the grain centre, so the kept mass moves with the centre's
  // velocity: p = m_kept v.
  EXPECT_LT((momentum - ratio * m0 * v).norm(), 1e-9 * m0 * v.norm());
  // Bonds: the template's, each inside one cluster, at rest (unloaded).
  EXPECT_EQ(world.bonds.size(), fragment_template(TemplateKind::kHybrid17).bonds.size());
  for (std::size_t k = 0; k < world.bonds.size(); ++k) {
    const auto a = p.slot_of(world.bonds.id_a[k]), b = p.slot_of(world.bonds.id_b[k]);
    EXPECT_EQ(p.cluster[a], p.cluster[b]);
    EXPECT_NEAR(world.bonds.rest_length[k], (p.x[b] - p.x[a]).norm(), 1e-15);
    EXPECT_EQ(world.bonds.fn[k], 0.0);
  }
}

TEST(Replacement, ConserveRuleKeepsMassAndLoseRuleOfUnbondedTemplates) {
  for (auto kind :
       {TemplateKind::kMcDowellDeBono2, TemplateKind::kLoboGuerrero8, TemplateKind::kCiantia14}) {
    for (auto rule : {MassRule::kLose, MassRule::kConserve}) {
      auto world = one_grain(Vec3::Zero(), Vec3::Zero());
      const double m0 = world.particles.mass[0];
      ReplacementOptions opt;
      opt.fragments = &fragment_template(kind);
      opt.mass_rule = rule;
      std::int32_t next_cluster = 0;
      const auto rq = request_for(0, {0, 0, 1}, {1, 0, 0});
      const auto ev = replace_grains(world, std::span(&rq, 1), opt, next_cluster);
      const double kept = rule == MassRule::kConserve ? 1.0 : fragment_template(kind).volume_ratio;
      EXPECT_NEAR(mass_of(world), kept * m0, 1e-12 * m0) << fragment_template(kind).name;
      EXPECT_NEAR(ev[0].mass_after + ev[0].mass_lost, m0, 1e-12 * m0);
      EXPECT_EQ(world.bonds.size(), 0u);
      EXPECT_EQ(next_cluster, 0) << "unbonded fragments belong to no cluster";
      for (auto c : world.particles.cluster) EXPECT_EQ(c, -1);
    }
  }
}

TEST(Replacement, ABondedBallTakesItsBondsAndOthersKeepTheirIds) {
  world::World world;
  world::ParticleInit g;
  g.radius = 1e-3;
  g.density = 2000;
  for (int k = 0; k < 3; ++k) {
    g.position = {2e-3 * k, 0, 0};
    world.particles.add(g);
  }
  world.bonds.add(0, 1, unit_bond(1e-3, 1e-3), {2e-3, 0, 0});
  world.bonds.add(1, 2, unit_bond(1e-3, 1e-3), {2e-3, 0, 0});
  world.bonds.refresh_slots(world.particles);
  ReplacementOptions opt;
  opt.fragments = &fragment_template(TemplateKind::kMcDowellDeBono2);
  std::int32_t next_cluster = 0;
  const auto rq = request_for(1, {0, 1, 0}, {1, 0, 0});
  const auto ev = replace_grains(world, std::span(&rq, 1), opt, next_cluster);
  ASSERT_EQ(ev.size(), 1u);
  EXPECT_EQ(ev[0].bonds_removed, 2u);
  EXPECT_EQ(world.bonds.size(), 0u);
  EXPECT_EQ(world.particles.size(), 4u);
  // The neighbours keep their ids and positions; the grain's id is retired.
  EXPECT_EQ(world.particles.x[world.particles.slot_of(0)], Vec3(0, 0, 0));
  EXPECT_EQ(world.particles.x[world.particles.slot_of(2)], Vec3(4e-3, 0, 0));
  EXPECT_EQ(world.particles.slot_of(1), std::numeric_limits<std::uint32_t>::max());
  EXPECT_EQ(ev[0].first_new_id, 3u);
}

TEST(Replacement, ReportsOverlapsWithNeighboursAndRejectsBadRequests) {
  auto world = one_grain(Vec3::Zero(), Vec3::Zero());
  world::ParticleInit n;
  n.radius = 0.5e-3;
  n.density = 2000;
  // Pressing into the grain along the plane normal (+z): McDowell's fragments sit on that axis.
  n.position = world.particles.x[0] + Vec3(0, 0, 1.4e-3);
  world.particles.add(n);
  ReplacementOptions opt;
  opt.fragments = &fragment_template(TemplateKind::kMcDowellDeBono2);
  std::int32_t next_cluster = 0;
  auto rq = request_for(0, {0, 0, 1}, {1, 0, 0});
  rq.neighbours = {1};
  const auto ev = replace_grains(world, std::span(&rq, 1), opt, next_cluster);
  // The upper fragment (radius 2^(-1/3) mm at +0.2063 mm) reaches z = 1 mm, as the grain did:
  // overlap with the neighbour = 0.7937 + 0.5 - (1.4 - 0.2063) = 0.1 mm, the grain's own,
  // i.e. 0.2 of the neighbour's radius; the lower fragment does not reach it.
  ASSERT_EQ(ev[0].neighbour_overlaps, 1u);
  const double r_frag = std::cbrt(0.5) * 1e-3, c = (1 - std::cbrt(0.5)) * 1e-3;
  EXPECT_NEAR(ev[0].max_overlap_ratio, (r_frag + 0.5e-3 - (1.4e-3 - c)) / 0.5e-3, 1e-9);

  ReplacementOptions none;
  auto bad = request_for(99, {0, 0, 1}, {1, 0, 0});
  EXPECT_THROW(replace_grains(world, std::span(&bad, 1), opt, next_cluster), std::invalid_argument);
  EXPECT_THROW(replace_grains(world, std::span(&rq, 1), none, next_cluster), std::invalid_argument);
  ReplacementOptions bonded;
  bonded.fragments = &fragment_template(TemplateKind::kHybrid17);
  auto rq1 = request_for(1, {0, 0, 1}, {1, 0, 0});
  EXPECT_THROW(replace_grains(world, std::span(&rq1, 1), bonded, next_cluster),
               std::invalid_argument)
      << "a bonded template without make_bond";
}

}  // namespace fragdem::breakage
