// The Brazilian and uniaxial tests (lab/protocols/concrete_lab.hpp) as a Protocol: strength,
// modulus and crack maps (seed sec. 6.4) from the loading curve of history.csv and the break log.
#include <fmt/format.h>

#include <filesystem>

#include "fragdem/io/csv_table.hpp"
#include "fragdem/lab/protocol.hpp"
#include "fragdem/lab/protocols/concrete_lab.hpp"

namespace fragdem::lab {

namespace fs = std::filesystem;

namespace {

// The loading curve as history.csv recorded it; a partial last line of a killed run is skipped.
std::vector<LoadPoint> loading_curve(const std::string& history) {
  const auto table = io::read_csv(history);
  const int t = table.column("time"), e = table.column("lab.strain"),
            st = table.column("lab.stress"), f = table.column("lab.platen_force");
  std::vector<LoadPoint> curve;
  if (t < 0 || e < 0 || st < 0 || f < 0) return curve;
  for (const auto& row : table.rows) {
    try {
      curve.push_back({std::stod(row[static_cast<std::size_t>(t)]),
                       std::stod(row[static_cast<std::size_t>(e)]),
                       std::stod(row[static_cast<std::size_t>(st)]),
                       std::stod(row[static_cast<std::size_t>(f)])});
    } catch (const std::exception&) {
    }
  }
  return curve;
}

class ConcreteTest final : public Protocol {
 public:
  void add_walls(const io::Scenario& s, world::World& w,
                 std::vector<ScenarioIssue>& issues) const override {
    add_concrete_walls(s, w, issues);
  }
  std::vector<io::StageConfig> stages(const io::Scenario& s, const world::World& w) const override {
    return concrete_stages(s, w);
  }
  std::vector<std::string> history_columns(const io::Scenario& /*s*/) const override {
    return concrete_history_columns();
  }
  void history_values(const io::Scenario& s, const world::World& w, const engine::Engine& /*e*/,
                      std::vector<double>& out) const override {
    concrete_history_values(s, w, out);
  }
  // Also so far, for a run stopped in its loading: the peak up to now, `end` the state now.
  Results report(const io::Scenario& s, const world::World& w, const FragmentationMonitor& m,
                 RunFiles& files, bool /*complete*/) const override {
    files.flush_history();
    const auto curve = loading_curve((fs::path(files.dir) / "history.csv").string());
    auto r = concrete_results(s, w, m, curve, files.dir).values;
    for (const char* name : {"50", "90", "100", "end"})
      files.file(fs::path("cracks") / fmt::format("cracks_{}.vtk", name));
    return r;
  }
};

}  // namespace

const Protocol& concrete_protocol() {
  static const ConcreteTest p;
  return p;
}

}  // namespace fragdem::lab
