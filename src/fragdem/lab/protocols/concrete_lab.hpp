// The concrete presets of seed ch. 6, `[lab] test = "brazilian" | "uniaxial"`: the first
// bonded_specimen generator's disc or cylinder between two plane platens (walls "top" and
// "bottom", normals -z and +z) placed on its highest and lowest balls.  Stages: "settle"
// (settle_steps, if any), "relax" (the cut specimen, until the unbalanced-force ratio is below
// the generator's relax_ratio), "load" (strain-controlled until the load has fallen below
// (1 - force_drop) x its peak, then post_peak_displacement more; or max_displacement).
//
// Strengths (seed sec. 6.2):
//   Brazilian tensile strength  BTS = 2 P / (pi D t)     (eq. 6.1, P/(pi R t))
//   uniaxial compressive strength UCS = P / A0, A0 = pi D^2 / 4   (eq. 6.2)
// P the peak of the mean platen force.  The strain is the platen approach over the loaded
// length (D for the disc, L for the cylinder); the stress is the strength formula at the
// current force.  Young's modulus is the least-squares slope of stress against strain over
// the pre-peak points between 10 % and 50 % of the peak (for the disc an apparent modulus of
// the splitting curve, not the material's E).
//
// Crack maps (seed figs. 6.12, 6.14): the broken bonds, as VTK point sets with their mode and
// bond type, at the first moments the pre-peak load reached 50 %, 90 % and 100 % of the peak,
// and at the end; and their counts near the platens (centre more than a third of the loaded
// length from the specimen's mid-plane) and in the central third (less than a sixth).
#pragma once
#include <string>
#include <utility>
#include <vector>

#include "fragdem/core/error.hpp"
#include "fragdem/io/scenario.hpp"
#include "fragdem/lab/stage.hpp"
#include "fragdem/world/world.hpp"

namespace fragdem::lab {

bool is_concrete_test(const io::Scenario& s);
const io::BondedSpecimenGenerator* concrete_specimen(const io::Scenario& s);
void add_concrete_walls(const io::Scenario& s, world::World& w, std::vector<ScenarioIssue>& issues);
std::vector<io::StageConfig> concrete_stages(const io::Scenario& s, const world::World& w);

std::vector<std::string> concrete_history_columns();
void concrete_history_values(const io::Scenario& s, const world::World& w,
                             std::vector<double>& out);

// One sample of the loading curve (from history.csv).
struct LoadPoint {
  double time = 0, strain = 0, stress = 0, force = 0;
};

struct ConcreteResults {
  std::vector<std::pair<std::string, double>> values;  // run.json "results"
  struct CrackMap {
    std::string name;  // "50", "90", "100", "end"
    double time = 0;   // [s]: breaks up to this time
    std::size_t count = 0, near_platens = 0, central_third = 0, tensile = 0, shear = 0;
  };
  std::vector<CrackMap> maps;
};

// Results from the loading curve and the break log; writes cracks/cracks_<name>.vtk under out.
ConcreteResults concrete_results(const io::Scenario& s, const world::World& w,
                                 const FragmentationMonitor& m, const std::vector<LoadPoint>& curve,
                                 const std::string& out);

}  // namespace fragdem::lab
