// Concrete genesis wired into a bonded_specimen (seed sec. 6.3.3; lab/concrete_aggregates.hpp),
// on a 10 x 20 mm cylinder of R_min = 0.5 mm balls with the shipped aggregate templates.  The
// same packing is built three times (the compaction is cached): as mortar, as concrete, and as
// a "concrete" whose aggregates and interfaces are mortar in all but name.  The checks use the
// mortar world as the independent reference:
//  - aggregate volume fraction: the volume of the balls given the aggregate material over the
//    mortar world's ball volume is within the 1 % tolerance of the target;
//  - voids: the volume missing from the concrete world is the target share of the specimen's
//    volume, to half a ball;
//  - bond types follow the zones the materials show: mortar-mortar bonds are mortar bonds,
//    mortar-aggregate bonds are interface bonds, aggregate-aggregate bonds aggregate (or
//    interface, between two aggregates), with the aggregate type's strength;
//  - ITZ: the interface bonds over the mortar-aggregate contacts (the mortar world's bonds
//    between the balls that remain, one of them aggregate) is alpha = 0.8 within 2 % (exact
//    before the voids, test_aggregate_itz.cpp; the voids then take bonds of either kind);
//  - platens: they touch the highest and lowest ball of either material and no ball starts
//    inside one (placed by the mortar's balls alone, they started inside the aggregates that
//    stood out: a Brazilian run began with a 150 kN contact), and the fixed ends' friction
//    holds for the aggregates' balls too;
//  - identity: with alpha = 1, no voids and an aggregate bond type equal to the mortar's, the
//    world is the mortar world bond for bond (same pairs, properties and relaxed state), so the
//    re-typing keeps each bond's state.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>

#include "fragdem/io/scenario_reader.hpp"
#include "fragdem/lab/world_builder.hpp"

namespace fs = std::filesystem;
using namespace fragdem;

// A named namespace, not an anonymous one: the unity build puts several test files into one
// translation unit, where their helpers would clash.
namespace concrete_genesis_test {

constexpr double kDiameter = 10e-3, kLength = 20e-3, kMinRadius = 0.5e-3, kRatio = 1.66;
constexpr double kTarget = 0.30, kVoid = 0.04, kAlpha = 0.8;

// A softening bond type of table 6.2's stiffnesses and ratios.
std::string bond_type(const std::string& name, const std::string& strength,
                      const std::string& energy) {
  return "[[bond_type]]\nname = \"" + name +
         "\"\nmodel = \"softening\"\nyoung = \"36.8 GPa\"\n"
         "tensile_strength = \"" +
         strength + "\"\n" + energy + "\nstiffness_ratio = 6.0\nstrength_ratio = 20.0\n";
}

std::string material(const std::string& name) {
  return "[[material]]\nname = \"" + name +
         "\"\nlaw = \"linear\"\nyoung = \"36.8 GPa\"\n"
         "shear_modulus = \"30.7 GPa\"\ndensity = \"2400 kg/m^3\"\nfriction = 0.5\n";
}

// The concrete is built for a uniaxial test, whose platens and their friction are set up with
// the world; the others run one step of a plain stage.
constexpr const char* kLab =
    "[lab]\ntest = \"uniaxial\"\nplaten_material = \"platen\"\nplaten_velocity = "
    "0.05\nwall_friction = 5.0\n";
constexpr const char* kStage = "[[stage]]\nname = \"none\"\nuntil = { steps = 1 }\n";

std::string scenario_text(const fs::path& cache, const std::string& aggregates) {
  // "itz" is the mortar bond under another name, so that interface bonds can be told apart.
  const bool lab = aggregates.find("granite") != std::string::npos;
  return "[run]\nseed = 3\n" + std::string(lab ? kLab : kStage) + material("mortar") +
         material("granite") + material("platen") +
         bond_type("mortar", "3.85 MPa", "fracture_energy = \"80 N/m\"") +
         bond_type("itz", "3.85 MPa", "fracture_energy = \"80 N/m\"") +
         bond_type("aggregate", "3.5 MPa", "ultimate_opening = \"41.56 um\"") + R"(
[[generate]]
kind = "bonded_specimen"
material = "mortar"
bond = "mortar"
shape = "cylinder"
diameter = "10 mm"
length = "20 mm"
min_radius = "0.5 mm"
genesis_stress = "0.614 MPa"
genesis_cache = ")" +
         cache.string() + "\"\n" + aggregates;
}

std::string aggregates_table(const std::string& bond, const std::string& interface, double alpha,
                             double voids, const std::string& material) {
  return "[generate.aggregates]\ntemplates = \"" + std::string(FRAGDEM_SOURCE_DIR) +
         "/examples/chapter6/aggregates\"\n"
         "sieve = [\"2.5 mm\", \"3.2 mm\", \"4 mm\"]\npercent_passing = [0, 40, 100]\n"
         "fraction = " +
         std::to_string(kTarget) + "\nitz_contact_ratio = " + std::to_string(alpha) +
         "\nvoid_ratio = " + std::to_string(voids) + "\nmaterial = \"" + material +
         "\"\nbond = \"" + bond + "\"\ninterface_bond = \"" + interface + "\"\n";
}

lab::BuiltWorld build(const std::string& aggregates) {
  const fs::path dir = fs::temp_directory_path() / "fragdem_concrete_genesis";
  fs::create_directories(dir);
  const auto s = io::read_scenario_string(scenario_text(dir / "cache", aggregates),
                                          (dir / "concrete.toml").string());
  return lab::build_world(s, 1);
}

double ball_volume(double r) { return 4.0 / 3.0 * std::numbers::pi * r * r * r; }

double value(const lab::BuiltWorld& b, const std::string& key) {
  for (const auto& [k, v] : b.specimens.at(0).values)
    if (k == key) return v;
  ADD_FAILURE() << "no " << key << " in the specimen report";
  return 0;
}

TEST(ConcreteGenesis, AggregatesItzAndVoidsOnABondedCylinder) {
  const lab::BuiltWorld mortar = build("");
  const lab::BuiltWorld concrete =
      build(aggregates_table("aggregate", "itz", kAlpha, kVoid, "granite"));
  const auto& m = mortar.world;
  const auto& c = concrete.world;
  const int granite = c.material_index("granite");
  const int t_mortar = 0, t_itz = 1, t_aggregate = 2;

  // Aggregate fraction, against the mortar world's ball volume.
  double all = 0, aggregate = 0, kept = 0;
  for (std::size_t i = 0; i < m.particles.size(); ++i) all += ball_volume(m.particles.radius[i]);
  for (std::size_t i = 0; i < c.particles.size(); ++i) {
    const double v = ball_volume(c.particles.radius[i]);
    kept += v;
    if (c.particles.material[i] == granite) aggregate += v;
  }
  ASSERT_GT(value(concrete, "aggregates"), 10.0);
  EXPECT_NEAR(aggregate / all, kTarget, 0.01 * kTarget);

  // Voids: the volume that went, as a share of the specimen's.
  const double specimen = std::numbers::pi / 4 * kDiameter * kDiameter * kLength;
  const double largest = ball_volume(kRatio * kMinRadius);
  EXPECT_NEAR((all - kept) / specimen, kVoid, 0.5 * largest / specimen);
  EXPECT_GT(m.particles.size(), c.particles.size());

  // Bond types by the zone the materials show; ITZ ratio over the brute-force contacts.
  std::size_t mixed_bonds = 0;
  for (std::size_t k = 0; k < c.bonds.size(); ++k) {
    const bool ga = c.particles.material[c.bonds.slot_a[k]] == granite;
    const bool gb = c.particles.material[c.bonds.slot_b[k]] == granite;
    const int t = c.bonds.type[k];
    if (!ga && !gb) {
      EXPECT_EQ(t, t_mortar) << "bond " << k;
    }
    if (ga != gb) {
      EXPECT_EQ(t, t_itz) << "bond " << k;
      ++mixed_bonds;
    }
    if (ga && gb) {
      EXPECT_TRUE(t == t_aggregate || t == t_itz) << "bond " << k;
    }
    if (t == t_aggregate) {
      EXPECT_DOUBLE_EQ(c.bonds.tensile_strength[k], 3.5e6);
      EXPECT_DOUBLE_EQ(c.bonds.shear_strength[k], 20 * 3.5e6);
    }
  }
  // The interface contacts: the mortar world's bonds whose balls both remain, one of them
  // granite (the balls of the concrete world are those of the mortar world at the same places).
  std::map<std::array<double, 3>, std::size_t> slot_at;
  for (std::size_t i = 0; i < c.particles.size(); ++i)
    slot_at[{c.particles.x[i].x(), c.particles.x[i].y(), c.particles.x[i].z()}] = i;
  auto in_concrete = [&](std::uint32_t slot) {
    const Vec3& p = m.particles.x[slot];
    const auto it = slot_at.find({p.x(), p.y(), p.z()});
    return it == slot_at.end() ? -1 : static_cast<long>(it->second);
  };
  std::size_t mixed_contacts = 0;
  for (std::size_t k = 0; k < m.bonds.size(); ++k) {
    const long a = in_concrete(m.bonds.slot_a[k]), b = in_concrete(m.bonds.slot_b[k]);
    if (a >= 0 && b >= 0)
      mixed_contacts += (c.particles.material[static_cast<std::size_t>(a)] == granite) !=
                        (c.particles.material[static_cast<std::size_t>(b)] == granite);
  }
  ASSERT_GT(mixed_contacts, 200u);
  EXPECT_NEAR(static_cast<double>(mixed_bonds) / static_cast<double>(mixed_contacts), kAlpha, 0.02);
  EXPECT_NEAR(value(concrete, "itz_contact_ratio"), kAlpha,
              0.5 / value(concrete, "bonds_interface_zone"));

  // Platens and their friction, for the balls of both materials.
  const auto& bottom = c.walls.at(static_cast<std::size_t>(c.wall_index("bottom")));
  const auto& top = c.walls.at(static_cast<std::size_t>(c.wall_index("top")));
  double lo = 1, hi = -1;
  for (std::size_t i = 0; i < c.particles.size(); ++i) {
    lo = std::min(lo, c.particles.x[i].z() - c.particles.radius[i]);
    hi = std::max(hi, c.particles.x[i].z() + c.particles.radius[i]);
  }
  EXPECT_DOUBLE_EQ(bottom.point.z(), lo);
  EXPECT_DOUBLE_EQ(top.point.z(), hi);
  const int platen = c.material_index("platen");
  for (const int mat : {c.material_index("mortar"), granite}) {
    bool found = false;
    for (const auto& o : c.overrides)
      found |= ((o.material_a == mat && o.material_b == platen) ||
                (o.material_a == platen && o.material_b == mat)) &&
               o.friction == 5.0;
    EXPECT_TRUE(found) << "no platen friction for material " << mat;
  }

  // Identity: mortar in all but name.
  const lab::BuiltWorld same = build(aggregates_table("itz", "itz", 1.0, 0.0, "mortar"));
  const auto& s = same.world;
  ASSERT_EQ(s.particles.size(), m.particles.size());
  ASSERT_EQ(s.bonds.size(), m.bonds.size());
  std::size_t renamed = 0;
  for (std::size_t k = 0; k < s.bonds.size(); ++k) {
    EXPECT_EQ(s.bonds.id_a[k], m.bonds.id_a[k]);
    EXPECT_EQ(s.bonds.id_b[k], m.bonds.id_b[k]);
    EXPECT_EQ(s.bonds.kn[k], m.bonds.kn[k]);
    EXPECT_EQ(s.bonds.kn_soft[k], m.bonds.kn_soft[k]);
    EXPECT_EQ(s.bonds.tensile_strength[k], m.bonds.tensile_strength[k]);
    EXPECT_EQ(s.bonds.opening[k], m.bonds.opening[k]);
    EXPECT_EQ(s.bonds.shear_displacement[k], m.bonds.shear_displacement[k]);
    EXPECT_EQ(s.bonds.damage[k], m.bonds.damage[k]);
    renamed += s.bonds.type[k] != t_mortar;
  }
  EXPECT_GT(renamed, 100u);  // the re-typed bonds were there to compare
}

// void_clearance (lab/concrete_aggregates.cpp): no ball whose centre lies within the clearance
// of the cylinder's surface is deleted, checked against the mortar world: every ball of it that
// the concrete world lacks lies at least that deep, by the distance to the side and the ends
// recomputed here; and the void ratio is still met to half a ball.
TEST(ConcreteGenesis, VoidClearanceKeepsTheVoidsOffTheSurface) {
  constexpr double kClearance = 2e-3;
  const lab::BuiltWorld mortar = build("");
  const lab::BuiltWorld concrete =
      build(aggregates_table("aggregate", "itz", kAlpha, kVoid, "granite") +
            "void_clearance = \"2 mm\"\n");
  const auto& m = mortar.world;
  const auto& c = concrete.world;
  std::map<std::array<double, 3>, int> in_concrete;
  for (std::size_t i = 0; i < c.particles.size(); ++i)
    in_concrete[{c.particles.x[i].x(), c.particles.x[i].y(), c.particles.x[i].z()}] = 1;
  double all = 0, missing = 0, shallowest = 1;
  std::size_t deleted = 0, skin = 0;
  for (std::size_t i = 0; i < m.particles.size(); ++i) {
    const Vec3& x = m.particles.x[i];
    const double v = ball_volume(m.particles.radius[i]);
    const double depth =
        std::min(0.5 * kDiameter - std::hypot(x.x(), x.y()), 0.5 * kLength - std::abs(x.z()));
    all += v;
    skin += depth < kClearance;
    if (in_concrete.count({x.x(), x.y(), x.z()})) continue;
    ++deleted;
    missing += v;
    shallowest = std::min(shallowest, depth);
  }
  ASSERT_GT(deleted, 10u);
  ASSERT_GT(skin, 100u);  // a skin of balls to be spared
  EXPECT_GE(shallowest, kClearance);
  const double specimen = std::numbers::pi / 4 * kDiameter * kDiameter * kLength;
  EXPECT_NEAR(missing / specimen, kVoid, 0.5 * ball_volume(kRatio * kMinRadius) / specimen);
  EXPECT_GT(value(concrete, "void_spared_balls"), 0.0);
  EXPECT_LE(value(concrete, "void_spared_balls"), static_cast<double>(skin));
  EXPECT_DOUBLE_EQ(value(concrete, "void_clearance"), kClearance);
}

}  // namespace concrete_genesis_test
