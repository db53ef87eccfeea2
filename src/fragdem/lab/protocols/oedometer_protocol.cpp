// The oedometer test (lab/protocols/oedometer_lab.hpp) as a Protocol: its stages, its history
// columns, the PSD snapshots of its compression (seed fig. 4.13) and its report of shapes and
// breakage indices (seed sec. 4.5.2-4.5.3).
#include <fmt/format.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include "fragdem/io/atomic_file.hpp"
#include "fragdem/lab/protocol.hpp"
#include "fragdem/lab/protocols/oedometer_lab.hpp"
#include "fragdem/lab/protocols/oedometer_report.hpp"

namespace fragdem::lab {

namespace fs = std::filesystem;

namespace {

class Oedometer final : public Protocol {
 public:
  void add_walls(const io::Scenario& s, world::World& w,
                 std::vector<ScenarioIssue>& issues) const override {
    add_oedometer_walls(s, w, issues);
  }
  std::vector<io::StageConfig> stages(const io::Scenario& s, const world::World& w) const override {
    return oedometer_stages(s, w);
  }
  bool apply_action(const io::SetAction& a, world::World& w, engine::Engine& e) const override {
    return apply_oedometer_action(a, w, e);
  }
  std::vector<std::string> history_columns(const io::Scenario& /*s*/) const override {
    return oedometer_history_columns();
  }
  void history_values(const io::Scenario& s, const world::World& w, const engine::Engine& e,
                      std::vector<double>& out) const override {
    oedometer_history_values(s, w, e, out);
  }
  // PSD snapshots: psd/psd_<k>.csv the first time the axial strain reaches the k-th strain of
  // lab.psd_strains, and psd/initial.csv when the compression starts (the reference of the
  // breakage indices at the end; a file, so that a resumed run finds it).
  void after_step(StepView& v) const override {
    if (v.stage.name != kCompressStage) return;
    const auto& strains = v.scenario.lab.as<io::OedometerTest>()->psd_strains;
    const double strain = oedometer_axial_strain(v.world);
    const fs::path initial = fs::path(v.files.dir) / "psd" / "initial.csv";
    if (!fs::exists(initial)) {
      fs::create_directories(initial.parent_path());
      io::write_file_atomic(v.files.file("psd/initial.csv"),
                            fmt::format("# start of the compression, time {} s, step {}\n",
                                        v.world.time, v.world.step) +
                                assembly_psd_csv(v.world));
    }
    int& written = v.state.snapshots_written;
    while (written < static_cast<int>(strains.size()) &&
           strain >= strains[static_cast<std::size_t>(written)]) {
      const double target = strains[static_cast<std::size_t>(written)];
      std::string text = fmt::format("# axial strain {} (listed {}), time {} s, step {}\n", strain,
                                     target, v.world.time, v.world.step);
      text += assembly_psd_csv(v.world);
      io::write_file_atomic(v.files.file(fs::path("psd") / fmt::format("psd_{}.csv", written)),
                            text);
      ++written;
    }
  }
  Results results(const io::Scenario& s, const world::World& w, const engine::Engine& e,
                  const FragmentationMonitor& /*loading*/) const override {
    return oedometer_results(s, w, e);
  }
  // shape.csv, and the breakage indices against the PSD at the start of the compression.
  Results report(const io::Scenario& s, const world::World& w,
                 const FragmentationMonitor& /*loading*/, RunFiles& files,
                 bool complete) const override {
    const fs::path initial = fs::path(files.dir) / "psd" / "initial.csv";
    if (!complete || !fs::exists(initial)) return {};  // the compression never started
    std::ifstream in(initial);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const double limit = s.breakage.enabled ? s.breakage.min_diameter : 0.0;
    auto r = oedometer_report(w, psd_from_csv(text), limit);
    io::write_file_atomic(files.file("shape.csv"), r.shape_csv);
    return r.results;
  }
};

}  // namespace

const Protocol& oedometer_protocol() {
  static const Oedometer p;
  return p;
}

}  // namespace fragdem::lab
