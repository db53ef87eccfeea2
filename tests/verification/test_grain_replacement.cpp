// Replacement breakage of one grain (seed sec. 4.4): a zeolite sphere (seed table 4.2) squeezed
// between two platens along z and confined more gently by two side walls along x.  With the
// max-contact-force criterion and a constant strength, the grain must split at the first check
// step where F_max / d^2 reaches its strength, on the plane the seed's rule predicts: it contains
// the max-force direction (z) and its normal is the minor principal direction (y here, the
// unloaded axis).  The replacement must close the mass and energy accounts with what it reports.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "fragdem/engine/engine.hpp"
#include "fragdem/lab/grain_breakage.hpp"
#include "fragdem/world/world.hpp"

using namespace fragdem;

namespace {

constexpr double kR = 0.68e-3;            // grain radius [m] (D50 = 1.36 mm, seed sec. 4.2.1)
constexpr double kG = 2.2e9, kNu = 0.25;  // seed table 4.2
constexpr double kE = 2 * kG * (1 + kNu);
constexpr double kZeoliteDensity = 2180;
constexpr double kStrength = 12e6;     // sigma_t0 [Pa]
constexpr double kSideOverlap = 8e-6;  // side walls pressed in by this much [m]

world::Material zeolite() {
  world::Material m;
  m.name = "zeolite";
  m.law = world::LawKind::kHertzMindlin;
  m.young = kE;
  m.shear_modulus = kG;
  m.poisson = kNu;
  m.density = kZeoliteDensity;
  m.friction = 0.5;
  m.restitution = 1.0;
  m.local_damping = 0.7;
  return m;
}

world::Material rigid() {
  world::Material m = zeolite();
  m.name = "steel";
  m.young = 1e40;
  m.shear_modulus = 1e40;
  m.poisson = 0;
  m.local_damping = 0;
  return m;
}

world::Wall plane(const std::string& name, const Vec3& point, const Vec3& normal) {
  world::Wall w;
  w.name = name;
  w.point = w.start_point = point;
  w.normal = normal;
  w.material = 1;
  return w;
}

struct Rig {
  world::World world;
  std::unique_ptr<engine::Engine> engine;
  explicit Rig(double velocity) {
    world.materials = {zeolite(), rigid()};
    world::ParticleInit g;
    g.radius = kR;
    g.density = kZeoliteDensity;
    world.particles.add(g);
    world.walls.push_back(plane("bottom", {0, 0, -kR}, {0, 0, 1}));
    auto top = plane("top", {0, 0, kR}, {0, 0, -1});
    top.velocity = {0, 0, -velocity};
    world.walls.push_back(top);
    world.walls.push_back(plane("left", {-kR + kSideOverlap, 0, 0}, {1, 0, 0}));
    world.walls.push_back(plane("right", {kR - kSideOverlap, 0, 0}, {-1, 0, 0}));
    engine::EngineOptions o;
    o.dt = 1e-7;
    engine = std::make_unique<engine::Engine>(world, o);
    engine->initialise();
  }
};

// Fragment bonds of the seed (sec. 4.5.1): lambda = 1.25, kn = E/(Ra+Rb), ks = G/(Ra+Rb),
// strengths 3.3 MPa.
world::BondParams seed_bond(double ra, double rb) {
  world::BondParams b;
  b.radius = 1.25 * std::min(ra, rb);
  b.kn = kE / (ra + rb);
  b.ks = kG / (ra + rb);
  b.tensile_strength = b.shear_strength = 3.3e6;
  return b;
}

lab::BondMaker seed_bonds() {
  return [](std::uint32_t) { return std::function<world::BondParams(double, double)>(seed_bond); };
}

lab::GrainBreakageSettings settings(breakage::MassRule rule) {
  lab::GrainBreakageSettings s;
  s.criterion = breakage::CriterionKind::kMaxContactForce;
  s.strength.kind = breakage::StrengthLaw::Kind::kConstant;
  s.strength.sigma0 = kStrength;
  s.check_every = 10;
  s.min_diameter = 0.2e-3;
  s.mass_rule = rule;
  return s;
}

double total_mass(const world::World& w) {
  double m = 0;
  for (double x : w.particles.mass) m += x;
  return m;
}

}  // namespace

TEST(GrainReplacement, SplitsWhenMaxForceOverDSquaredReachesStrengthOnTheSeedPlane) {
  Rig rig(0.05);
  lab::GrainBreakage gb(settings(breakage::MassRule::kLose), seed_bonds(), 0);
  const double d = 2 * kR;
  const double mass0 = total_mass(rig.world);
  double last_checked_ratio = 0;  // F_max/d^2 / strength at the last check that did not break
  for (int step = 0; step < 200000 && gb.events().empty(); ++step) {
    gb.before_step(*rig.engine);
    rig.engine->step(true);
    const bool check = rig.world.step % 10 == 0;
    // The platen forces are the grain's largest contact forces (the side walls push less).
    const double fmax = std::max(rig.world.walls[0].force.norm(), rig.world.walls[1].force.norm());
    const double residual_before = rig.engine->energy().residual();
    const double stored_before = rig.engine->energy().kinetic() + rig.engine->energy().stored();
    const std::size_t broke = gb.replace_broken(*rig.engine);
    if (check && broke == 0) last_checked_ratio = fmax / (d * d) / kStrength;
    if (broke == 0) continue;

    ASSERT_EQ(gb.events().size(), 1u);
    const auto& ev = gb.events()[0];
    // Criterion: reached now, not at the previous check.
    EXPECT_GE(fmax / (d * d), kStrength);
    EXPECT_NEAR(ev.stress, fmax / (d * d), 1e-6 * ev.stress);
    EXPECT_LT(last_checked_ratio, 1.0);
    EXPECT_GT(last_checked_ratio, 0.98) << "the load step between checks is small";
    // Plane: normal along y (sigma3, the unloaded axis) within 1 deg.
    EXPECT_LT(breakage::plane_angle_deg(ev.normal, Vec3::UnitY()), 1.0);
    EXPECT_FALSE(ev.plane_degenerate);
    // Fragments: two 17-ball clusters of generation 1 with the template's bonds.
    const auto& tmpl = breakage::fragment_template(breakage::TemplateKind::kHybrid17);
    EXPECT_EQ(rig.world.particles.size(), tmpl.spheres.size());
    EXPECT_EQ(rig.world.bonds.size(), tmpl.bonds.size());
    for (std::size_t i = 0; i < rig.world.particles.size(); ++i) {
      EXPECT_EQ(rig.world.particles.generation[i], 1);
      EXPECT_GE(rig.world.particles.cluster[i], 0);
      // No fragment ball lies across the breakage plane y = 0.
      EXPECT_GE(std::abs(rig.world.particles.x[i].y()), rig.world.particles.radius[i] - 1e-12 * kR);
    }
    // Mass: what is left plus what is reported lost is the grain.
    EXPECT_NEAR(total_mass(rig.world) + ev.mass_lost, mass0, 1e-12 * mass0);
    EXPECT_NEAR(total_mass(rig.world), tmpl.volume_ratio * mass0, 1e-12 * mass0);
    // Energy: the ledger books the jump, so the work-energy residual does not move.
    const double stored_after = rig.engine->energy().kinetic() + rig.engine->energy().stored();
    EXPECT_NEAR(ev.energy_change, stored_after - stored_before, 1e-9 * std::abs(stored_before));
    EXPECT_NEAR(rig.engine->energy().residual(), residual_before,
                1e-9 * rig.engine->energy().boundary_work);
  }
  ASSERT_EQ(gb.events().size(), 1u) << "the grain never broke";
}

TEST(GrainReplacement, ConserveRuleKeepsTheMassAndTheRunGoesOn) {
  Rig rig(0.05);
  lab::GrainBreakage gb(settings(breakage::MassRule::kConserve), seed_bonds(), 0);
  const double mass0 = total_mass(rig.world);
  int after = 0;
  for (int step = 0; step < 200000 && after < 2000; ++step) {
    gb.before_step(*rig.engine);
    rig.engine->step(true);
    gb.replace_broken(*rig.engine);
    if (!gb.events().empty()) ++after;
  }
  ASSERT_FALSE(gb.events().empty());
  EXPECT_NEAR(gb.events()[0].mass_lost, 0.0, 1e-12 * mass0);
  // Later fragment splits keep the mass too; the fragments' bonds may break.
  EXPECT_NEAR(total_mass(rig.world), mass0, 1e-9 * mass0);
  // The run stays stable and the ledger closes through the replacements.
  const auto& e = rig.engine->energy();
  EXPECT_LT(std::abs(e.residual()), 0.01 * e.boundary_work);
}
