#include "fragdem/run/breakage_model_command.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <numbers>

#include "fragdem/core/error.hpp"
#include "fragdem/io/csv_writer.hpp"
#include "fragdem/io/json_file.hpp"
#include "fragdem/run/breakage_model_config.hpp"
#include "fragdem/run/run_driver.hpp"

namespace fragdem::run {
namespace {

namespace fs = std::filesystem;

void write_csv(const std::string& path, const std::vector<theory::BreakageRecord>& rows) {
  io::CsvWriter csv(
      path,
      {"step", "p", "q", "volumetric_strain", "axial_strain", "B", "breakage_dissipation",
       "plastic_dissipation", "dissipation_ratio", "yield_residual", "work_input", "stored_energy"},
      4096);
  for (const auto& r : rows) {
    const double v[] = {static_cast<double>(r.step),
                        r.p,
                        r.q,
                        r.volumetric_strain,
                        r.axial_strain,
                        r.breakage,
                        r.breakage_dissipation,
                        r.plastic_dissipation,
                        r.dissipation_ratio,
                        r.yield_residual,
                        r.work,
                        r.stored_energy};
    csv.write_row(v);
  }
}

nlohmann::json summary(const BreakageModelConfig& c,
                       const std::vector<theory::BreakageRecord>& rows) {
  const auto& p = c.parameters;
  const auto& last = rows.back();
  double max_residual = 0;
  for (const auto& r : rows)
    if (r.yielding) max_residual = std::max(max_residual, std::abs(r.yield_residual));
  const double balance =
      last.work - last.stored_energy - last.breakage_dissipation - last.plastic_dissipation;
  nlohmann::json j;
  j["model"] = "breakage mechanics (Einav 2007; seed sec. 5.2)";
  j["parameters"] = {{"reference_pressure", p.reference_pressure},
                     {"bulk_stiffness", p.bulk_stiffness},
                     {"shear_stiffness", p.shear_stiffness},
                     {"stiffness_exponent", p.stiffness_exponent},
                     {"grading_index", p.grading_index},
                     {"critical_breakage_energy", p.critical_breakage_energy},
                     {"critical_state_ratio", p.critical_state_ratio},
                     {"initial_pressure", p.initial_pressure}};
  j["path"] = c.path_name;
  j["control"] = c.loading.control == theory::LoadingControl::kPressure ? "pressure" : "strain";
  j["coupling"] = c.coupling_name;
  if (c.coupling.kind == theory::CouplingKind::kConstant)
    j["omega_deg"] = c.coupling.omega * 180 / std::numbers::pi;
  j["increments"] = c.loading.increments;
  j["critical_breakage_pressure"] = theory::critical_breakage_pressure(p);
  j["final"] = {{"p", last.p},
                {"q", last.q},
                {"volumetric_strain", last.volumetric_strain},
                {"axial_strain", last.axial_strain},
                {"B", last.breakage},
                {"breakage_dissipation", last.breakage_dissipation},
                {"plastic_dissipation", last.plastic_dissipation},
                {"dissipation_ratio", std::isfinite(last.dissipation_ratio)
                                          ? nlohmann::json(last.dissipation_ratio)
                                          : nlohmann::json(nullptr)},
                {"work_input", last.work},
                {"stored_energy", last.stored_energy}};
  j["checks"] = {{"max_abs_yield_residual_on_surface", max_residual},
                 {"energy_balance_error", balance},
                 {"energy_balance_relative_error", last.work != 0 ? balance / last.work : 0.0}};
  return j;
}

}  // namespace

int run_breakage_model(const BreakageModelRequest& request) {
  BreakageModelConfig config;
  try {
    config = read_breakage_model_file(request.file, request.overrides);
  } catch (const ScenarioError& e) {
    std::cerr << e.what();
    return kExitInvalid;
  }
  try {
    const auto rows = theory::run_loading_path(config.parameters, config.coupling, config.loading);
    fs::create_directories(request.out_dir);
    write_csv((fs::path(request.out_dir) / "breakage_model.csv").string(), rows);
    io::write_json_atomic((fs::path(request.out_dir) / "breakage_model.json").string(),
                          summary(config, rows));
    if (!request.quiet) {
      const auto& f = rows.back();
      std::cout << fmt::format(
          "breakage-model: {} path, {} coupling, {} increments: p = {:.6g} Pa, q = {:.6g} Pa, "
          "eps_v = {:.6g}, B = {:.6g}; {}/breakage_model.csv\n",
          config.path_name, config.coupling_name, config.loading.increments, f.p, f.q,
          f.volumetric_strain, f.breakage, request.out_dir);
    }
    return kExitCompleted;
  } catch (const std::invalid_argument& e) {
    std::cerr << request.file << ": error: " << e.what() << "\n";
    return kExitInvalid;
  } catch (const std::exception& e) {
    std::cerr << "fragdem breakage-model: " << e.what() << "\n";
    return kExitFailed;
  }
}

}  // namespace fragdem::run
