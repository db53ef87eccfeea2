// What an oedometer test with breakage ends with (seed sec. 4.5.2-4.5.3): the breakage indices
// of the final PSD against the PSD at the start of the compression, and the shape of every
// particle (a bonded component counts as one particle, as in the PSD).
//
// Shape (seed sec. 4.5.3): FR = D_min / D_med and AR = D_max / D_min of the particle's minimum-
// volume bounding box (measure/particle_shape.hpp).  A single sphere has FR = AR = 1 exactly
// and is not sent through the box search.  The histograms use the seed's classes (FR in steps
// of 0.1; AR 1-2, 2-3, above 3, with 1-2 split at 1.5) over all particles and over those at or
// above a size limit (the seed's XCT resolution, 0.2 mm, below which its images see nothing).
#pragma once
#include <string>
#include <utility>
#include <vector>

#include "fragdem/measure/psd.hpp"
#include "fragdem/world/world.hpp"

namespace fragdem::lab {

struct OedometerReport {
  std::vector<std::pair<std::string, double>> results;  // for run.json "results"
  std::string shape_csv;                                // one row per particle
};

// The PSD written by assembly_psd_csv (columns mass and equivalent_diameter; '#' lines are
// comments).  Throws std::runtime_error when a column is missing or a row does not parse.
measure::Psd psd_from_csv(const std::string& text);

// initial: the PSD at the start of the compression; size_limit [m]: the lower size of the
// second set of shape histograms (<= 0: none).
OedometerReport oedometer_report(const world::World& w, const measure::Psd& initial,
                                 double size_limit);

}  // namespace fragdem::lab
