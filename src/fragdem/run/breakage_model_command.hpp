// `fragdem breakage-model FILE --out DIR [--set key=value]`: integrates the breakage
// mechanics material point (theory/breakage_loading_path.hpp) along the path of FILE
// (breakage_model_config.hpp) and writes
//   DIR/breakage_model.csv   one row per increment, step 0 the initial state: step, p [Pa],
//                            q [Pa], volumetric_strain, axial_strain, B, breakage_dissipation
//                            [J/m^3], plastic_dissipation [J/m^3], dissipation_ratio (of the
//                            increment, "inf" where only plastic work is done), yield_residual,
//                            then work_input and stored_energy [J/m^3] for the energy balance
//   DIR/breakage_model.json  the parameters as read (SI), the path, the final values, p_cB,
//                            the largest |y| on the yield surface and the energy balance error
// Exit codes as `fragdem run`: 0 done, 2 invalid input (issues on stderr), 1 failed (a
// pressure the response cannot reach, a return mapping that did not converge, a write error).
#pragma once
#include <string>
#include <vector>

namespace fragdem::run {

struct BreakageModelRequest {
  std::string file;                    // the TOML input
  std::string out_dir;                 // created if missing
  std::vector<std::string> overrides;  // --set key=value
  bool quiet = false;                  // no summary line on stdout
};

int run_breakage_model(const BreakageModelRequest& request);

}  // namespace fragdem::run
