// The progress line as a user sees it: `fragdem run` on a pseudo-terminal (util-linux
// `script`), its frames read back from what the terminal received.  For a single-grain crush,
// and a Brazilian test with its specimen's genesis, every stage that has a measure shows a
// fraction that moves, never goes backwards and ends at 100 %, with an ETA of the run's own
// scale (not the 55 hours once shown for a crush of seconds), and the load against its peak.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <regex>
#include <string>
#include <vector>

#include "support/slurp.hpp"

namespace fs = std::filesystem;
using fragdem::test_support::slurp;

namespace {

struct Frame {
  std::string stage, text;
  double percent = -1;
};

// Runs `args` through `script` so that fragdem's stderr is a terminal; returns the frames: the
// pieces between carriage returns and newlines, with the erase-line escapes removed.
std::vector<Frame> frames_on_a_terminal(const std::string& name, const std::string& args) {
  const fs::path d = fs::temp_directory_path() / ("fragdem_progress_" + name);
  fs::remove_all(d);
  fs::create_directories(d / "cache");
  std::ofstream(d / "cmd.sh") << std::string(FRAGDEM_BINARY) << " run " << args << " --out "
                              << (d / "out").string() << " --threads 1\n";
  const std::string cmd = "script -qfec 'sh " + (d / "cmd.sh").string() + "' /dev/null > " +
                          (d / "terminal.txt").string() + " 2>&1";
  EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
  std::string text = slurp(d / "terminal.txt");
  text = std::regex_replace(text, std::regex("\x1b\\[2K"), "");
  std::vector<Frame> frames;
  const std::regex percent(R"(\] +([0-9.]+)%)");
  std::size_t start = 0;
  while (start < text.size()) {
    const std::size_t end = std::min(text.find('\r', start), text.find('\n', start));
    const std::string piece =
        text.substr(start, end == std::string::npos ? std::string::npos : end - start);
    if (!piece.empty()) {
      Frame f;
      f.text = piece;
      const auto bracket = piece.find(" [");
      const auto gap = piece.find("  ");
      f.stage = piece.substr(0, std::min(bracket, gap));
      std::smatch m;
      if (std::regex_search(piece, m, percent)) f.percent = std::stod(m[1]);
      frames.push_back(f);
    }
    if (end == std::string::npos) break;
    start = end + 1;
  }
  return frames;
}

std::vector<Frame> of_stage(const std::vector<Frame>& frames, const std::string& stage) {
  std::vector<Frame> out;
  for (const auto& f : frames)
    if (f.stage == stage) out.push_back(f);
  return out;
}

// Moves, never backwards, ends at 100 %.
void expect_honest_fraction(const std::vector<Frame>& frames, const std::string& stage,
                            std::size_t min_distinct) {
  std::vector<double> p;
  for (const auto& f : frames)
    if (f.percent >= 0) p.push_back(f.percent);
  ASSERT_FALSE(p.empty()) << stage << ": no fraction shown";
  EXPECT_TRUE(std::is_sorted(p.begin(), p.end())) << stage << ": the fraction went backwards";
  std::vector<double> distinct = p;
  distinct.erase(std::unique(distinct.begin(), distinct.end()), distinct.end());
  EXPECT_GE(distinct.size(), min_distinct) << stage << ": the fraction barely moved";
  EXPECT_LT(p.front(), 50.0) << stage;
  EXPECT_EQ(p.back(), 100.0) << stage;
}

// Every ETA shown is under `limit_seconds`.
void expect_sane_eta(const std::vector<Frame>& frames, double limit_seconds,
                     const std::string& stage) {
  const std::regex eta(R"(ETA ([0-9]+):([0-9]+):([0-9]+))");
  int shown = 0;
  for (const auto& f : frames) {
    std::smatch m;
    if (!std::regex_search(f.text, m, eta)) continue;
    ++shown;
    const double s = 3600.0 * std::stod(m[1]) + 60.0 * std::stod(m[2]) + std::stod(m[3]);
    EXPECT_LT(s, limit_seconds) << stage << ": " << f.text;
  }
  EXPECT_GT(shown, 0) << stage << ": no ETA shown";
}

}  // namespace

TEST(ProgressTerminal, ASingleGrainCrushShowsTheLoadAgainstItsPeakAndAnHonestEta) {
  // A 0.4 mm grain (1,735 balls) crushed in about 3,100 steps, a few seconds.
  const auto frames = frames_on_a_terminal(
      "crush", std::string(FRAGDEM_SOURCE_DIR) +
                   "/examples/chapter3/single_grain_crush.toml --set 'generate[0].diameter=0.4 mm' "
                   "--set 'lab.platen_velocity=2e-5 mm/s'");
  const auto crush = of_stage(frames, "crush");
  ASSERT_GE(crush.size(), 5u) << "too few frames to judge";
  expect_honest_fraction(crush, "crush", 4);
  expect_sane_eta(crush, 600, "crush");
  EXPECT_TRUE(std::any_of(crush.begin(), crush.end(), [](const Frame& f) {
    return f.text.find("F/Fpeak") != std::string::npos;
  }));
}

TEST(ProgressTerminal, ABrazilianTestShowsItsGenesisPhasesAndItsLoading) {
  // A 16 x 8 mm mortar disc: a genesis of about 20,000 steps, then the loading to the split.
  const auto frames = frames_on_a_terminal(
      "brazilian",
      std::string(FRAGDEM_SOURCE_DIR) +
          "/examples/chapter6/brazilian_mortar.toml --set 'generate[0].diameter=16 mm' "
          "--set 'generate[0].length=8 mm' --set 'lab.platen_velocity=0.01 m/s' --set "
          "'generate[0].genesis_cache=" +
          (fs::temp_directory_path() / "fragdem_progress_brazilian" / "cache").string() + "'");
  const auto scaling = of_stage(frames, "genesis: compaction (radius scaling)");
  ASSERT_FALSE(scaling.empty()) << "the genesis showed nothing";
  expect_honest_fraction(scaling, "radius scaling", 2);
  EXPECT_FALSE(of_stage(frames, "genesis: relaxation of the bonded box").empty());
  const auto load = of_stage(frames, "load");
  ASSERT_GE(load.size(), 3u);
  expect_honest_fraction(load, "load", 3);
  EXPECT_TRUE(std::any_of(load.begin(), load.end(), [](const Frame& f) {
    return f.text.find("F/Fpeak") != std::string::npos;
  }));
}
