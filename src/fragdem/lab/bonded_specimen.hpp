// A bonded-particle specimen by the Potyondy & Cundall (2004) genesis, as seed sec. 6.3.2 uses
// it for mortar: a box larger than the specimen is compacted to the isotropic genesis stress
// with its floaters grown (lab/compacted_assembly.hpp); every contact gets a bond; the walls
// are removed and the bonded box relaxes until its unbalanced-force ratio is below
// relax_ratio; then the specimen is cut out of it, a disc (axis y) or a cylinder (axis z),
// keeping the balls whose centres lie inside and the bonds between them.
//
// The locked-in stress (P&C 2004 sec. 3.1) is the mean stress tensor of the relaxed box,
//   sigma = -(1 / V) sum_c x_c (x) f_c   (Christoffersen et al. 1981, compression positive),
// over its contacts and bonds, V the box's bulk volume.  It is what the bonds hold after the
// walls are gone: the compaction's stress minus what the relaxation let out.
#pragma once
#include <cstdint>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "fragdem/core/vec3.hpp"
#include "fragdem/io/scenario.hpp"
#include "fragdem/lab/compacted_assembly.hpp"
#include "fragdem/world/bond_store.hpp"

namespace fragdem::lab {

struct BondedSpecimen {
  std::vector<Vec3> centres;     // [m], in the scenario's frame (the specimen centred on `center`)
  std::vector<double> radii;     // [m]
  world::BondStore bonds;        // the relaxed bonds of the kept balls (ids = indices into centres)
  CompactedAssembly compaction;  // the report of the compaction (box frame, centred on the origin)
  bool compaction_cached = false;        // read from the compaction cache
  double porosity = 0;                   // of the cut specimen: 1 - V_balls / V_specimen
  Mat3 locked_in_stress = Mat3::Zero();  // of the relaxed box, compression positive [Pa]
  double locked_in_mean = 0;             // trace / 3 [Pa]
  long long relax_steps = 0;
  double relax_ratio = 0;     // unbalanced-force ratio at the end of the relaxation
  std::size_t box_bonds = 0;  // bonds installed in the box
};

// `make_bond(ra, rb)` gives the properties of a new bond (lab::BondFactory::make).  The
// compaction and the relaxation use `material` with local damping 0.7 (PFC's default for
// quasi-static genesis); the returned specimen is at rest.  A non-empty `cache_dir` keeps
// compacted boxes between runs (lab/compaction_cache.hpp).  The compaction runs on
// g.genesis_threads when set, else on `threads`; the relaxation of the bonded box always on
// `threads`.
BondedSpecimen make_bonded_specimen(
    const io::BondedSpecimenGenerator& g, const world::Material& material,
    const std::function<world::BondParams(double, double)>& make_bond, std::uint64_t seed,
    int threads, const std::string& cache_dir = "");

// What run.json reports of a specimen's genesis (flat name -> value, SI).
struct SpecimenReport {
  std::vector<std::pair<std::string, double>> values;
};
SpecimenReport specimen_report(const BondedSpecimen& s, double density, std::size_t bonds,
                               double wall_seconds);

// A flattened disc (flat_angle = 2 alpha): the distance from its centre to the plane of each
// flat, r cos(alpha) + R_mean.  The specimen is the region of its ball centres (centres within
// r of the axis), so the balls that touch a flat have their centres about R_mean below its
// plane, on the chord of half-width r sin(alpha): the platen then bears on the flat of width
// D sin(alpha) the scenario asked for.  (A plane at r cos(alpha) would make that chord, and the
// bearing width, twice as wide on a 40 mm disc of 1 mm balls.)
double flat_distance(const io::BondedSpecimenGenerator& g);

// True when a point, relative to the specimen centre, lies inside its disc or cylinder.
bool inside_specimen(const io::BondedSpecimenGenerator& g, const Vec3& relative);

// Distance from a point, relative to the specimen centre, to the nearest of the surfaces that
// inside_specimen tests (the round face, the two ends, a flat's plane): positive inside,
// negative outside.  Used for the void clearance (concrete_aggregates.cpp).
double surface_distance(const io::BondedSpecimenGenerator& g, const Vec3& relative);

}  // namespace fragdem::lab
