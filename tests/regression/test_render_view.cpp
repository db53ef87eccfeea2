// scripts/render_view: the rendered 3D views of a crushed grain (VTK, offscreen under
// xvfb-run), fragments at the end and the bonds broken by the peak, written into the run
// folder as PNGs and listed in its manifest.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "support/cli.hpp"
#include "support/slurp.hpp"
#include "support/temp_dir.hpp"

namespace fs = std::filesystem;
using fragdem::test_support::run_cli;
using fragdem::test_support::slurp;

TEST(RenderView, ACrushedGrainsFragmentsAndCracksAsPngs) {
  if (std::system("/usr/bin/python3 -c 'import vtk' > /dev/null 2>&1") != 0)
    GTEST_SKIP() << "python3-vtk9 is not installed (scripts/setup installs it)";
  const fs::path d = fragdem::test_support::fresh_temp_dir("render_view");
  // A 0.3 mm grain crushed past its first peak in a fraction of a second.
  const auto r =
      run_cli("run " + std::string(FRAGDEM_SOURCE_DIR) +
                  "/examples/chapter3/single_grain_crush.toml --out " + (d / "out").string() +
                  " --quiet --threads 1 --set 'generate[0].diameter=0.3 mm' --set "
                  "'lab.platen_velocity=5e-5 mm/s'",
              d);
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string cmd = std::string(FRAGDEM_SOURCE_DIR) + "/scripts/render_view " +
                          (d / "out").string() + " > " + (d / "render.txt").string() + " 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << slurp(d / "render.txt");
  const std::string manifest = slurp(d / "out" / "fragdem_manifest.txt");
  for (const char* name : {"view_fragments.png", "view_cracks_peak.png", "view_cracks_end.png"}) {
    const std::string png = slurp(d / "out" / name);
    ASSERT_GT(png.size(), 10000u) << name << ": an empty picture";
    EXPECT_EQ(png.substr(1, 3), "PNG") << name;
    EXPECT_NE(manifest.find(name), std::string::npos) << name << " is not in the manifest";
  }
  // The peak view shows as many broken bonds as the run counted at its first peak.
  const auto run = nlohmann::json::parse(slurp(d / "out" / "run.json"));
  const long long at_peak = std::llround(run["results"]["broken_bonds_at_peak"].get<double>());
  ASSERT_GT(at_peak, 0);
  const std::string text = slurp(d / "render.txt");
  EXPECT_NE(text.find("view_cracks_peak.png (" + std::to_string(at_peak) + " broken bonds)"),
            std::string::npos)
      << text;
}
