// [[generate]] kind = "random_fill": reading (SI values, every error at its file position and
// key), and the world it builds for the seed's oedometer fill (sec. 4.5.1: a 15 mm x 30 mm
// cylinder, normal grading with Cu = 1.07 and D50 = 1.36 mm), checked pair by pair.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <set>

#include "fragdem/genesis/size_distribution.hpp"
#include "fragdem/io/scenario_json.hpp"
#include "fragdem/io/scenario_keys.hpp"
#include "fragdem/io/scenario_reader.hpp"
#include "fragdem/lab/world_builder.hpp"
#include "support/scenario_issues.hpp"

namespace fragdem::io {
namespace {

using test_support::at;
using test_support::dump;
using test_support::expect_issue;
using test_support::issues_of;
using test_support::kScenarioFile;

const std::string kFillBase = R"toml(
[[material]]
name = "zeolite"
density = "2180 kg/m^3"
shear_modulus = "2.2 GPa"
poisson = 0.25

[[stage]]
until = { steps = 10 }
)toml";

// The seed's generation cylinder and grading; the solid fraction gives the 12.25 mm sample at
// 44.5 % porosity once deposited: (1 - 0.445) x 12.25 / 30.
const std::string kSeedFill = R"toml(
[[generate]]
kind = "random_fill"
material = "zeolite"
region = "cylinder"
center = "0 0 0 mm"
radius = "7.5 mm"
height = "30 mm"
sizes = "normal"
uniformity = 1.07
d50 = "1.36 mm"
solid_fraction = 0.2266
)toml";

// A scratch folder for scenario and CSV files, removed afterwards.
struct TempDir {
  std::filesystem::path path;
  explicit TempDir(const std::string& name) : path(std::filesystem::temp_directory_path() / name) {
    std::filesystem::create_directories(path);
  }
  ~TempDir() { std::filesystem::remove_all(path); }
};

TEST(ScenarioRandomFill, CylinderWithSeedGradingParsesToSi) {
  const std::string text = kFillBase + kSeedFill + R"toml(
min_gap = "0.01 mm"
max_attempts = 500
velocity = "0 0 -0.1 m/s"
)toml";
  const Scenario s = read_scenario_string(text, kScenarioFile);
  ASSERT_EQ(s.generators.size(), 1u);
  const auto& g = std::get<RandomFillGenerator>(s.generators[0]);
  EXPECT_EQ(g.material, "zeolite");
  const auto& cyl = std::get<genesis::FillCylinder>(g.region);
  EXPECT_EQ(cyl.base_centre, Vec3::Zero());
  EXPECT_DOUBLE_EQ(cyl.radius, 7.5e-3);
  EXPECT_DOUBLE_EQ(cyl.height, 30e-3);
  // Cu and D50 go through genesis::normal_sd_for_uniformity ...
  const auto& n = std::get<genesis::NormalSizes>(g.sizes.kind);
  const auto fit = genesis::normal_sd_for_uniformity(1.36e-3, 1.07);
  EXPECT_DOUBLE_EQ(n.mean, fit.mean);
  EXPECT_DOUBLE_EQ(n.sd, fit.sd);
  // ... whose result is near the narrow-grading hand estimate s/mu = (Cu - 1) / (z60 - Cu z10)
  // = 0.07 / (0.2533 + 1.07 x 1.2816) = 0.0431 (within 3 %), with the number mean below D50.
  EXPECT_NEAR(n.sd / n.mean, 0.07 / (0.2533 + 1.07 * 1.2816), 0.03 * 0.0431);
  EXPECT_LT(n.mean, 1.36e-3);
  EXPECT_FALSE(n.min.has_value());
  EXPECT_DOUBLE_EQ(*g.uniformity, 1.07);
  EXPECT_DOUBLE_EQ(*g.d50, 1.36e-3);
  EXPECT_DOUBLE_EQ(std::get<genesis::SolidFraction>(g.target).fraction, 0.2266);
  EXPECT_DOUBLE_EQ(g.options.min_gap, 1e-5);
  EXPECT_EQ(g.options.max_attempts, 500u);
  EXPECT_DOUBLE_EQ(g.velocity.z(), -0.1);

  const auto j = scenario_to_json(s)["generators"][0];
  EXPECT_EQ(j["kind"], "random_fill");
  EXPECT_EQ(j["region"], "cylinder");
  EXPECT_EQ(j["sizes"], "normal");
  EXPECT_DOUBLE_EQ(j["radius"].get<double>(), 7.5e-3);
  EXPECT_DOUBLE_EQ(j["d50"].get<double>(), 1.36e-3);
  EXPECT_DOUBLE_EQ(j["solid_fraction"].get<double>(), 0.2266);
}

TEST(ScenarioRandomFill, BoxUniformCountAndDefaults) {
  const std::string text = kFillBase + R"toml(
[[generate]]
kind = "random_fill"
material = "zeolite"
region = "box"
min = [0, 0, 0]
max = "10 8 20 mm"
sizes = "uniform"
min_diameter = "0.8 mm"
max_diameter = "1.6 mm"
count = 50

[[generate]]
kind = "random_fill"
material = "zeolite"
region = "cylinder"
radius = "5 mm"
height = "10 mm"
sizes = "normal"
mean_diameter = "1 mm"
sd_diameter = "0.1 mm"
min_diameter = "0.9 mm"
count = 10
)toml";
  const Scenario s = read_scenario_string(text, kScenarioFile);
  ASSERT_EQ(s.generators.size(), 2u);
  const auto& box = std::get<RandomFillGenerator>(s.generators[0]);
  const auto& b = std::get<genesis::FillBox>(box.region);
  EXPECT_EQ(b.lo, Vec3::Zero());
  EXPECT_NEAR((b.hi - Vec3(10e-3, 8e-3, 20e-3)).norm(), 0, 1e-15);
  const auto& u = std::get<genesis::UniformSizes>(box.sizes.kind);
  EXPECT_DOUBLE_EQ(u.min, 0.8e-3);
  EXPECT_DOUBLE_EQ(u.max, 1.6e-3);
  EXPECT_EQ(std::get<genesis::GrainCount>(box.target).count, 50u);
  EXPECT_EQ(box.options.min_gap, 0.0);         // documented default
  EXPECT_EQ(box.options.max_attempts, 1000u);  // documented default
  EXPECT_EQ(box.velocity, Vec3::Zero());
  EXPECT_FALSE(box.uniformity.has_value());

  const auto& cyl = std::get<RandomFillGenerator>(s.generators[1]);
  EXPECT_EQ(std::get<genesis::FillCylinder>(cyl.region).base_centre, Vec3::Zero());  // default
  const auto& n = std::get<genesis::NormalSizes>(cyl.sizes.kind);
  EXPECT_DOUBLE_EQ(n.mean, 1e-3);
  EXPECT_DOUBLE_EQ(n.sd, 0.1e-3);
  EXPECT_DOUBLE_EQ(*n.min, 0.9e-3);
  EXPECT_FALSE(n.max.has_value());
}

TEST(ScenarioRandomFill, TableSizesReadTheCsvNextToTheScenario) {
  TempDir dir("fragdem_random_fill_table");
  std::ofstream(dir.path / "grading.csv") << "diameter,percent_passing\n"
                                             "0.0008, 0\n"
                                             "0.0012, 40\n\n"
                                             "0.0016, 100\n";
  const std::string text = kFillBase + R"toml(
[[generate]]
kind = "random_fill"
material = "zeolite"
region = "cylinder"
radius = "7.5 mm"
height = "30 mm"
sizes = "table"
psd_file = "grading.csv"
count = 20
)toml";
  const Scenario s = read_scenario_string(text, (dir.path / "deposit.toml").string());
  const auto& g = std::get<RandomFillGenerator>(s.generators[0]);
  EXPECT_EQ(g.psd_file, (dir.path / "grading.csv").string());
  const auto& t = std::get<genesis::TabulatedSizes>(g.sizes.kind);
  EXPECT_EQ(t.diameter, (std::vector<double>{0.0008, 0.0012, 0.0016}));
  EXPECT_EQ(t.percent_passing, (std::vector<double>{0, 40, 100}));
}

TEST(ScenarioRandomFill, PsdFileErrorsNameTheCsvLine) {
  TempDir dir("fragdem_random_fill_bad_table");
  // Line 4 of the CSV lowers the percent passing.
  std::ofstream(dir.path / "bad.csv") << "diameter,percent_passing\n"
                                         "0.0008,0\n"
                                         "0.0012,40\n"
                                         "0.0014,30\n"
                                         "0.0016,100\n";
  std::ofstream(dir.path / "text.csv") << "diameter,percent_passing\n0.0008,0\n0.0012,forty\n";
  const std::string entry = R"toml(
[[generate]]
kind = "random_fill"
material = "zeolite"
region = "cylinder"
radius = "7.5 mm"
height = "30 mm"
sizes = "table"
count = 20
)toml";
  const std::string text = kFillBase + entry + "psd_file = \"bad.csv\"\n" + entry +
                           "psd_file = \"text.csv\"\n" + entry + "psd_file = \"none.csv\"\n" +
                           entry;
  const std::string file = (dir.path / "s.toml").string();
  const auto issues = issues_of(text, {}, file);
  expect_issue(issues, at(text, "\"bad.csv\"", 0, file), "generate[0].psd_file",
               "\"bad.csv\" line 4: percent passing must not decrease");
  expect_issue(issues, at(text, "\"text.csv\"", 0, file), "generate[1].psd_file",
               "\"text.csv\" line 3: percent passing 'forty' is not a finite number");
  expect_issue(issues, at(text, "\"none.csv\"", 0, file), "generate[2].psd_file",
               "cannot read \"none.csv\"");
  expect_issue(issues, at(text, "[[generate]]", 3, file), "generate[3].psd_file",
               "missing required key `psd_file` for sizes = \"table\"");
  EXPECT_EQ(issues.size(), 4u) << dump(issues);
}

TEST(ScenarioRandomFill, EachErrorHasItsPositionAndKey) {
  // One broken entry per [[generate]]; the rest of each entry is valid.
  const std::string fill = "kind = \"random_fill\"\nmaterial = \"zeolite\"\n";
  const std::string cyl = "region = \"cylinder\"\nradius = \"7.5 mm\"\nheight = \"30 mm\"\n";
  const std::string normal =
      "sizes = \"normal\"\nmean_diameter = \"1.35 mm\"\nsd_diameter = \"0.06 mm\"\n";
  const std::string n100 = "count = 100\n";
  const std::vector<std::string> entries = {
      /*0*/ fill + "region = \"sphere\"\n" + normal + n100,
      /*1*/ fill + "region = \"cylinder\"\nradius = \"7.5 mm\"\n" + normal + n100,
      /*2*/ fill + cyl + "min = [0, 0, 0]\n" + normal + n100,
      /*3*/ fill + "region = \"box\"\nmin = \"0 0 0 mm\"\nmax = \"10 -1 10 mm\"\n" + normal + n100,
      /*4*/ fill + cyl + normal + "uniformity = 1.07\n" + n100,
      /*5*/ fill + cyl + "sizes = \"uniform\"\nmin_diameter = 0\nmax_diameter = \"1 mm\"\n" + n100,
      /*6*/ fill + cyl + normal + "count = 10\nsolid_fraction = 0.2\n",
      /*7*/ fill + cyl + normal,
      /*8*/ fill + cyl + "sizes = \"normal\"\nuniformity = 3.0\nd50 = \"1 mm\"\n" + n100,
      /*9*/ fill + cyl + normal + "solid_fraction = 1.5\n",
      /*10*/ fill + "region = \"cylinder\"\nradius = \"0.5 mm\"\nheight = \"30 mm\"\n" + normal +
          n100,
      /*11*/ fill + cyl + normal + "count = [1, 2, 3]\n",
      /*12*/ fill + cyl + normal + n100 + "spacing = \"1 mm\"\n",
      /*13*/
      "kind = \"lattice\"\nmaterial = \"zeolite\"\nradius = \"1 mm\"\nspacing = \"2 mm\"\n"
      "count = [1, 1, 1]\nsizes = \"normal\"\n",
      /*14*/
      "kind = \"lattice\"\nmaterial = \"zeolite\"\nradius = \"1 mm\"\nspacing = \"2 mm\"\n"
      "count = 5\n",
      /*15*/ fill + cyl +
          "sizes = \"uniform\"\nmin_diameter = \"1 mm\"\nmax_diameter = \"2 mm\"\n"
          "sd_diameter = \"0.1 mm\"\n" +
          n100,
      /*16*/ fill + cyl + normal + "min_diameter = \"1.4 mm\"\nmax_diameter = \"1.3 mm\"\n" + n100,
      /*17*/ fill + cyl + normal + n100 + "max_attempts = 0\n",
  };
  std::string text = kFillBase;
  std::vector<std::size_t> starts;  // offset of each entry's [[generate]] header
  for (const auto& e : entries) {
    text += "\n";
    starts.push_back(text.size());
    text += "[[generate]]\n" + e;
  }
  const auto issues = issues_of(text);
  // "test.toml:L:C" of `needle` in entry k, moved `shift` characters on (to reach a value).
  const auto in_entry = [&](int k, const std::string& needle, std::size_t shift = 0) {
    const std::size_t p = text.find(needle, starts[static_cast<std::size_t>(k)]);
    EXPECT_NE(p, std::string::npos) << k << " " << needle;
    return at(text.substr(0, p + shift) + "@", "@");
  };
  expect_issue(issues, in_entry(0, "region = \"sphere\"", 9), "generate[0].region",
               "unknown value \"sphere\"; expected one of \"cylinder\", \"box\"");
  expect_issue(issues, in_entry(1, "[[generate]]"), "generate[1].height",
               "missing required key `height` for region = \"cylinder\"; expected a length");
  expect_issue(issues, in_entry(2, "min ="), "generate[2].min",
               "does not apply to region = \"cylinder\"; it is used with region = \"box\"");
  expect_issue(issues, in_entry(3, "max = \"10 -1 10 mm\"", 6), "generate[3].max",
               "max -0.001 m is not above min 0 m along y");
  expect_issue(issues, in_entry(4, "uniformity = 1.07", 13), "generate[4].uniformity",
               "both a grading (uniformity, d50) and moments");
  expect_issue(issues, in_entry(5, "min_diameter = 0", 15), "generate[5].min_diameter",
               "expected a value > 0 for sizes = \"uniform\", got 0");
  expect_issue(issues, in_entry(6, "solid_fraction = 0.2", 17), "generate[6].solid_fraction",
               "both count and solid_fraction given; expected exactly one");
  expect_issue(issues, in_entry(7, "[[generate]]"), "generate[7].count",
               "expected `count = N` (grains) or `solid_fraction`");
  expect_issue(issues, in_entry(8, "uniformity = 3.0", 13), "generate[8].uniformity",
               "Cu 3 exceeds what a normal distribution with sd <= mean reaches");
  expect_issue(issues, in_entry(9, "solid_fraction = 1.5", 17), "generate[9].solid_fraction",
               "out of range: expected a value in (0, 1), got 1.5");
  // mu + 3 sd = 1.53 mm does not fit in 2 x 0.5 mm.
  expect_issue(issues, in_entry(10, "region = \"cylinder\"", 9), "generate[10].region",
               "does not fit in the region (0.001 m across at its narrowest)");
  expect_issue(issues, in_entry(11, "count = [1, 2, 3]", 8), "generate[11].count",
               "expected an integer, got an array of 3 elements");
  expect_issue(issues, in_entry(12, "spacing ="), "generate[12].spacing",
               "does not apply to \"random_fill\"; it is used with \"lattice\"");
  expect_issue(issues, in_entry(13, "sizes ="), "generate[13].sizes",
               "does not apply to \"lattice\"; it is used with \"random_fill\"");
  expect_issue(issues, in_entry(14, "count = 5", 8), "generate[14].count",
               "expected an array of 3 integers");
  expect_issue(issues, in_entry(15, "sd_diameter ="), "generate[15].sd_diameter",
               "does not apply to sizes = \"uniform\"; it is used with sizes = \"normal\"");
  expect_issue(issues, in_entry(16, "min_diameter = \"1.4 mm\"", 15), "generate[16].min_diameter",
               "must be below max");
  expect_issue(issues, in_entry(17, "max_attempts = 0", 15), "generate[17].max_attempts",
               "expected a value >= 1, got 0");
  EXPECT_EQ(issues.size(), entries.size()) << dump(issues);
}

// Keys listed twice (generate[].count: [nx, ny, nz] or N) must never both apply to one kind,
// or the reader's choice between them would depend on list order.
TEST(ScenarioRandomFill, SharedKeyPathsAreSplitByKind) {
  std::map<std::string, std::vector<const KeySpec*>> by_path;
  for (const auto& s : scenario_keys()) by_path[s.path].push_back(&s);
  int shared = 0;
  for (const auto& [path, specs] : by_path) {
    if (specs.size() < 2) continue;
    ++shared;
    std::set<std::string> kinds;
    for (const KeySpec* s : specs) {
      EXPECT_FALSE(s->applies_to.empty()) << path;
      for (const auto& k : s->applies_to) EXPECT_TRUE(kinds.insert(k).second) << path << " " << k;
    }
    // Each kind finds the entry that names it.
    for (const KeySpec* s : specs)
      for (const auto& k : s->applies_to) EXPECT_EQ(find_key_spec(path, k), s) << path << " " << k;
  }
  // generate[].center, radius, count (random_fill); diameter, porosity, bond, bond_gap
  // (bonded_specimen, like hcp_cluster's but with other meanings or defaults); lab.
  // platen_material, post_peak_displacement, max_displacement, wall_friction, axial_strain
  // (each lab test declares its own default or meaning: io/lab_tests/).
  EXPECT_EQ(shared, 12);
}

double sphere_volume(double r) { return 4.0 / 3.0 * std::numbers::pi * r * r * r; }

// The seed's assembly (sec. 4.5.1) built as a world: every grain inside the 15 x 30 mm cylinder
// and clear of every other grain (all pairs), the solid volume on target.
TEST(ScenarioRandomFill, SeedOedometerWorldHasEveryGrainInsideAndNoOverlap) {
  const std::string text = kFillBase + kSeedFill;
  const Scenario s = read_scenario_string(text, kScenarioFile);
  const auto built = lab::build_world(s);
  const auto& p = built.world.particles;
  const double R = 7.5e-3, H = 30e-3;
  // Hand estimate: 0.2266 x pi 7.5^2 x 30 mm^3 over the mean grain volume (pi/6) E[d^3] of the
  // fitted normal, E[d^3] ~ mu^3 + 3 mu s^2 = 2.4876 mm^3 (mu = 1.3524, s = 0.0590 mm):
  // 0.2266 x 5301.4 / 1.3025 = 922 grains.
  ASSERT_NEAR(static_cast<double>(p.size()), 922.0, 0.03 * 922.0);
  const auto& n =
      std::get<genesis::NormalSizes>(std::get<RandomFillGenerator>(s.generators[0]).sizes.kind);
  double volume = 0, v_max = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double r = p.radius[i];
    const Vec3& x = p.x[i];
    EXPECT_LE(std::hypot(x.x(), x.y()) + r, R * (1 + 1e-12)) << i;
    EXPECT_GE(x.z() - r, -1e-15) << i;
    EXPECT_LE(x.z() + r, H * (1 + 1e-12)) << i;
    EXPECT_GE(2 * r, n.mean - 3 * n.sd - 1e-15) << i;  // default truncation mu +- 3 s
    EXPECT_LE(2 * r, n.mean + 3 * n.sd + 1e-15) << i;
    EXPECT_EQ(p.cluster[i], -1);
    EXPECT_EQ(p.generation[i], 0);
    EXPECT_EQ(p.material[i], 0);
    EXPECT_EQ(p.fixed[i], 0);
    EXPECT_EQ(p.v[i], Vec3::Zero());
    EXPECT_NEAR(p.mass[i], 2180 * sphere_volume(r), 1e-12 * p.mass[i]);
    volume += sphere_volume(r);
    v_max = std::max(v_max, sphere_volume(r));
  }
  int overlaps = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t j = i + 1; j < p.size(); ++j)
      if ((p.x[i] - p.x[j]).norm() < (p.radius[i] + p.radius[j]) * (1 - 1e-12)) ++overlaps;
  EXPECT_EQ(overlaps, 0);
  // Drawing stops at the grain nearest the target: off by at most half the largest grain.
  const double target = 0.2266 * std::numbers::pi * R * R * H;
  EXPECT_LE(std::abs(volume - target), 0.5 * v_max);

  // Same seed, same grains; another seed, another fill.
  const auto again = lab::build_world(s);
  ASSERT_EQ(again.world.particles.size(), p.size());
  EXPECT_EQ(again.world.particles.x, p.x);
  const auto other =
      lab::build_world(read_scenario_string(text + "[run]\nseed = 2\n", kScenarioFile));
  EXPECT_NE(other.world.particles.x.front(), p.x.front());
}

TEST(ScenarioRandomFill, TwoEntriesGetIndependentStreams) {
  const std::string entry = R"toml(
[[generate]]
kind = "random_fill"
material = "zeolite"
region = "box"
sizes = "uniform"
min_diameter = "1 mm"
max_diameter = "1 mm"
count = 5
)toml";
  const std::string text = kFillBase + entry + "min = \"0 0 0 mm\"\nmax = \"10 10 10 mm\"\n" +
                           entry + "min = \"20 0 0 mm\"\nmax = \"30 10 10 mm\"\n";
  const auto& p = lab::build_world(read_scenario_string(text, kScenarioFile)).world.particles;
  ASSERT_EQ(p.size(), 10u);
  // Equal boxes 20 mm apart: identical streams would repeat the first fill shifted by 20 mm.
  for (std::size_t i = 0; i < 5; ++i) {
    EXPECT_LT(p.x[i].x(), 10e-3);
    EXPECT_GT(p.x[5 + i].x(), 20e-3);
  }
  EXPECT_GT((p.x[5] - p.x[0] - Vec3(20e-3, 0, 0)).norm(), 1e-6);
}

TEST(ScenarioRandomFill, GrainsWithoutRoomAreAScenarioErrorWhenTheWorldIsBuilt) {
  // 200 grains of 1 mm in a 4 mm cube: 200 x 0.524 mm^3 = 105 mm^3 of solid for 64 mm^3.
  const std::string text = kFillBase + R"toml(
[[generate]]
kind = "random_fill"
material = "zeolite"
region = "box"
min = [0, 0, 0]
max = "4 4 4 mm"
sizes = "uniform"
min_diameter = "1 mm"
max_diameter = "1 mm"
count = 200
max_attempts = 50
)toml";
  const Scenario s = read_scenario_string(text, kScenarioFile);  // the reader cannot know
  try {
    lab::build_world(s);
    ADD_FAILURE() << "no error";
  } catch (const ScenarioError& e) {
    ASSERT_EQ(e.issues().size(), 1u) << e.what();
    const auto& issue = e.issues()[0];
    EXPECT_EQ(fmt::format("{}:{}:{}", issue.where.file, issue.where.line, issue.where.column),
              at(text, "[[generate]]"));
    EXPECT_EQ(issue.key_path, "generate[0]");
    unsigned placed = 0, total = 0, failed = 0;
    ASSERT_EQ(std::sscanf(issue.message.c_str(), "random fill placed %u of %u grains: %u found",
                          &placed, &total, &failed),
              3)
        << issue.message;
    EXPECT_EQ(total, 200u);
    EXPECT_EQ(placed + failed, 200u);
    // Equal 1 mm spheres with centres in a 3 mm cube: at most a simple-cubic-like count fits,
    // and never more solid than the box holds.
    EXPECT_LT(placed * sphere_volume(0.5), 64.0);
    EXPECT_GT(failed, 0u);
    EXPECT_NE(issue.message.find("make the region taller, ask for fewer grains"),
              std::string::npos);
  }
}

}  // namespace
}  // namespace fragdem::io
