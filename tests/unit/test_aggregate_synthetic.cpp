// Synthetic aggregate templates: class proportions and ratios, point counts, reproducibility,
// and `fragdem aggregates` files read back as the same templates.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "fragdem/genesis/synthetic_aggregates.hpp"
#include "fragdem/io/aggregate_library.hpp"
#include "fragdem/run/aggregate_command.hpp"

namespace fs = std::filesystem;

namespace fragdem::genesis {

namespace {
const std::vector<SyntheticAggregate>& twenty() {
  static const auto s = synthetic_aggregates(20, 6);
  return s;
}
}  // namespace

TEST(AggregateSynthetic, TwentyTemplatesInTheirZinggClasses) {
  const auto& s = twenty();
  ASSERT_EQ(s.size(), 20u);
  std::array<int, 4> count{};
  for (const auto& a : s) {
    SCOPED_TRACE(a.name);
    const ZinggClass c = zingg_class(a.shape.elongation(), a.shape.flatness());
    EXPECT_EQ(c, a.target);
    ++count[static_cast<std::size_t>(c)];
    EXPECT_GE(a.shape.elongation(), 0.40);
    EXPECT_GE(a.shape.flatness(), 0.35);
    EXPECT_GE(a.shape.vertices.size(), 100u);
    EXPECT_LE(a.cloud.size(), 2000u);
    const double box = a.shape.box_extents.prod();  // the hull fills part of its box
    EXPECT_GT(a.shape.volume, 0.4 * box);
    EXPECT_LT(a.shape.volume, box);
    EXPECT_NEAR(a.shape.box_extents[1], 1.0, 1e-12);
  }
  EXPECT_EQ(count, (std::array<int, 4>{10, 4, 4, 2}));
  EXPECT_EQ(s[0].name, "granite_01");
  EXPECT_EQ(s[19].name, "granite_20");
}

TEST(AggregateSynthetic, SeedReproducesAndChangesShapes) {
  const auto a = synthetic_aggregates(2, 6), b = synthetic_aggregates(2, 7);
  EXPECT_EQ(a[1].cloud, twenty()[1].cloud);
  EXPECT_NE(a[1].cloud, b[1].cloud);
  EXPECT_THROW(synthetic_aggregates(0, 1), std::invalid_argument);
}

TEST(AggregateSynthetic, CommandWritesPlyFilesThatReadBack) {
  const fs::path d = fs::temp_directory_path() / "fragdem_AggregateSynthetic_command";
  fs::remove_all(d);
  ASSERT_EQ(fragdem::run::run_aggregates({d.string(), 3, 6, true}), 0);
  const auto back = fragdem::io::load_aggregate_templates(d.string());
  ASSERT_EQ(back.size(), 3u);
  for (std::size_t k = 0; k < 3; ++k) {
    const AggregateTemplate& t = twenty()[k].shape;
    EXPECT_EQ(back[k].name, t.name);
    EXPECT_NEAR(back[k].volume, t.volume, 1e-6);
    EXPECT_NEAR(back[k].elongation(), t.elongation(), 1e-6);
    EXPECT_NEAR(back[k].flatness(), t.flatness(), 1e-6);
  }
  std::ifstream readme(d / "README.md");
  std::stringstream text;
  text << readme.rdbuf();
  EXPECT_NE(text.str().find("--seed 6"), std::string::npos);
  EXPECT_NE(text.str().find("| granite_02.ply | elongated |"), std::string::npos);
  EXPECT_EQ(fragdem::run::run_aggregates({"", 3, 6, true}), 2);
}

TEST(AggregateSynthetic, ExampleFilesMatchTheGenerator) {
  // examples/chapter6/aggregates was written by `fragdem aggregates --count 20 --seed 6`.
  const auto files = fragdem::io::load_aggregate_templates(std::string(FRAGDEM_SOURCE_DIR) +
                                                           "/examples/chapter6/aggregates");
  ASSERT_EQ(files.size(), 20u);
  for (std::size_t k = 0; k < 20; ++k) {
    EXPECT_EQ(files[k].name, twenty()[k].name);
    EXPECT_NEAR(files[k].volume, twenty()[k].shape.volume, 1e-6) << files[k].name;
    EXPECT_NEAR(files[k].elongation(), twenty()[k].shape.elongation(), 1e-6) << files[k].name;
    EXPECT_NEAR(files[k].flatness(), twenty()[k].shape.flatness(), 1e-6) << files[k].name;
  }
}

}  // namespace fragdem::genesis
