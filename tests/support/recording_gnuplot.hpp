// The plot tests' gnuplot: a script first on PATH that keeps what it is fed in DIR/script.gp
// and passes it on to the real gnuplot, so a test reads the labels and data of a figure.
#pragma once
#include <filesystem>
#include <fstream>
#include <string>

#include "fragdem/run/plot_gnuplot.hpp"

#define SKIP_WITHOUT_GNUPLOT()       \
  if (!fragdem::run::find_gnuplot()) \
  GTEST_SKIP() << "gnuplot is not installed (scripts/setup installs gnuplot-nox)"

namespace fragdem::test_support {

// The environment for run_cli that puts the recording gnuplot first.
inline std::string recording_gnuplot(const std::filesystem::path& d) {
  const std::filesystem::path bin = d / "bin";
  std::filesystem::create_directories(bin);
  std::ofstream(bin / "gnuplot") << "#!/bin/sh\ntee '" << (d / "script.gp").string() << "' | '"
                                 << *fragdem::run::find_gnuplot() << "'\n";
  std::filesystem::permissions(bin / "gnuplot", std::filesystem::perms::owner_all);
  return "PATH=" + bin.string() + ":\"$PATH\"";
}

}  // namespace fragdem::test_support
