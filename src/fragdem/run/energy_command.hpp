// `fragdem energy`: the energy estimation of seed sec. 5.3 for one confined comminution test
// (theory/energy_estimate.hpp has the arithmetic and its equations).
//
// Inputs
//   load curve   --load FILE: a fragdem history.csv (columns wall.top.fz, wall.top.uz: the
//                particles' force on the top platen and its displacement, SI; the work input is
//                then -sum F du, the work of the platen on the sample), or any CSV whose force
//                and displacement columns are named by --force-column / --displacement-column
//                (default: its two columns, force first), with units in the header
//                ("force [kN]", "displacement [mm]") or given by --force-unit /
//                --displacement-unit (default SI); the work input is then sum F du (seed eq. 5.20).
//   PSDs         --initial-psd, --final-psd: the oedometer's psd/*.csv (columns mass,
//                equivalent_diameter: one row per particle) or a grading table (columns
//                diameter [m], percent_passing [%], as random_fill's psd_file).
//   --run DIR    shorthand: DIR/history.csv, DIR/psd/initial.csv and the last DIR/psd/psd_<k>.csv
//                of a `fragdem run` of the oedometer preset.
//   mass         --mass, or the sum of the initial PSD's mass column; density --density (2750
//                kg/m^3, seed table 5.2); Gamma --gamma (0.5 N/m, seed sec. 5.3.4).
//   PSD model    --psd-model measured (default: the curve as read, log-linear between its
//                points; a fragdem PSD is a list of particles, exact, with nothing to smooth) or
//                fitted (the seed's procedure, sec. 5.3.3: seed eq. 5.17 fitted by
//                theory::fit_psd_law, which the seed needed to describe measured sieve curves; its
//                fractal part puts mass below the smallest measured size, reported as "not
//                counted" unless --r-min reaches down to it).  Used for the surfaces and the DEM
//                sample.  --r-min: lower radius of the eq. 5.18 sums (default: each PSD's
//                smallest size).
//   elastic      --elastic VALUE (J/kg, e.g. "1.54 N*mm/g"), or the DEM step: --elastic-scenario
//                FILE (an oedometer scenario whose [[generate]] 0 has sizes = "table"; see
//                examples/chapter5/estimation/elastic.toml) run once per --seeds (1,2,3) with
//                generate[0].psd_file set to the final PSD truncated below --r-t, run.seed set,
//                then --elastic-set overrides.  The strain energy (the engine ledger, exact for
//                linear and Hertz contacts; seed eq. 5.21 for linear ones) is read at the first
//                history row whose --stress-column (oedometer.axial_stress_top) reaches
//                --final-stress (default: the maximum stress of the load curve).
//   --tables DIR the seed's tables as CSV (examples/chapter5/seed_tables): table 5.6 recomputed
//                for all tests from tables 5.4, 5.5 and the input energies of 5.6.
// Outputs in --out: energy_estimate.md (tables laid out as seed tables 5.4, 5.5 and 5.6, then
// the details), energy_estimate.csv (one row per test, energies in N mm/g), energy_estimate.json
// (SI and table units).  Exit codes: 0 done; 1 a DEM run failed or missed the stress; 2 bad
// input (missing file or column, bad unit), with a message naming file, column and what was
// expected.
#pragma once
#include <string>
#include <vector>

namespace fragdem::run {

struct EnergyRequest {
  std::string out_dir;
  std::string label = "sample";  // the "Test" column
  // Load curve
  std::string run_dir;                            // --run DIR
  std::string load_file;                          // --load FILE
  std::string force_column, displacement_column;  // empty: automatic (see above)
  std::string force_unit, displacement_unit;      // empty: from the header, else SI
  std::string area;  // cross-section for stress = F / A when no stress column
  // PSDs and material
  std::string initial_psd, final_psd;
  std::string mass;  // quantities as strings with units, e.g. "12 g"
  std::string density = "2750 kg/m^3";
  std::string gamma = "0.5 N/m";
  std::string psd_model = "measured";  // measured | fitted
  std::string r_min;                   // lower radius of the eq. 5.18 sums; empty: the PSD's
  double alpha = 2.5;                  // fractal dimension of eq. 5.15 (theory/psd_law.hpp)
  int bins = 200;                      // N of seed eq. 5.18
  std::string initial_void_ratio;      // table 5.5; empty: from the history if it has it
  std::string final_stress;            // the test's final stress; empty: max of the curve
  // Elastic energy
  std::string elastic;           // given value per unit mass (J/kg), skips the DEM step
  std::string elastic_scenario;  // the DEM step's scenario
  std::vector<std::string> elastic_overrides;
  std::vector<long long> seeds = {1, 2, 3};
  std::string r_t;  // truncation radius; empty: none
  std::string stress_column = "oedometer.axial_stress_top";
  int threads = 1;
  bool quiet = false;
  // Seed tables mode
  std::string tables_dir;
};

int run_energy(const EnergyRequest& request);

}  // namespace fragdem::run
