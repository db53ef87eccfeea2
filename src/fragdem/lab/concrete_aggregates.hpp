// A concrete specimen from a bonded mortar specimen (seed sec. 6.3.3, steps 2-6): the coarse
// aggregates placed in the cut specimen by genesis::make_concrete (grading, eta iteration,
// labels, ITZ bonds, voids), in the frame that needs (a cylinder along z: a disc's axis y is
// turned onto z by the cyclic permutation (x, y, z) -> (z, x, y), a rotation, so the
// placement's uniform orientations are unchanged).  The caller applies the result:
//   concrete.fit.labels.label[i] >= 0   ball i takes the aggregate material;
//   concrete.voids.is_deleted[i]        ball i is left out;
//   concrete.bond_keep[k] == 0          bond k is left out (ITZ gap or a deleted ball);
//   concrete.itz.zone[k]                the bond type: mortar, aggregate or interface.
#pragma once
#include <cstdint>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "fragdem/genesis/concrete_specimen.hpp"
#include "fragdem/lab/bonded_specimen.hpp"
#include "fragdem/world/world.hpp"

namespace fragdem::lab {

struct ConcreteLayout {
  genesis::ConcreteSpecimen concrete;
  std::vector<std::pair<std::string, double>> report;  // run.json "specimen" entries (flat, SI)
};

// The material index of the aggregates' balls: [generate.aggregates] material, else the
// specimen's (also for a specimen without aggregates).
int aggregate_material(const io::BondedSpecimenGenerator& g, const world::World& w);

// Throws genesis::AggregateFitError when the fraction cannot be met, std::invalid_argument or
// std::runtime_error for options the genesis rejects (a bad alpha, more voids than mortar).
ConcreteLayout lay_out_concrete(const BondedSpecimen& specimen,
                                const io::BondedSpecimenGenerator& g,
                                std::span<const genesis::AggregateTemplate> templates,
                                std::uint64_t seed);

}  // namespace fragdem::lab
