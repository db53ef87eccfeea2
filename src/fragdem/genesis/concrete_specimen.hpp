// A concrete specimen from a bonded mortar specimen (seed sec. 6.3.3, steps 2-6): coarse
// aggregates placed and the spheres inside them labelled, eta iterated until the measured
// aggregate fraction meets the target, then the ITZ bonds thinned and the voids deleted.
//
// eta iteration (seed step 4: "update the parameter eta accordingly, and repeat step 2 to 4 if
// the difference is larger than 1 %"): with phi(eta) the measured volume fraction of
// aggregate_labels.hpp and phi* the target,
//   eta_0 = phi*,   eta_{k+1} = eta_k phi* / phi(eta_k)      (a fixed point of phi ~ eta),
// stopping at the first |phi - phi*| <= tol phi* (tol relative, seed 1 %).  phi is about linear
// in eta (the overlaps and boundary cuts remove a near-constant share), so one or two updates
// suffice; the draws of iteration k come from seed mixed with k, so a near-miss is not repeated.
// Throws AggregateFitError after max_iterations, or when eta would have to exceed eta_max
// (placement jammed: the RSA of equivalent spheres cannot hold more).
#pragma once
#include <cstdint>
#include <span>
#include <stdexcept>
#include <vector>

#include "fragdem/genesis/aggregate_labels.hpp"
#include "fragdem/genesis/itz_bonds.hpp"
#include "fragdem/genesis/void_spheres.hpp"

namespace fragdem::genesis {

struct ConcreteOptions {
  FillRegion region;     // the specimen (cylinder along z, or box) [m]
  GradingCurve grading;  // coarse aggregates, by mass
  PlacementOptions placement;
  double target_fraction = 0.45;  // phi* (seed sec. 6.5.2: "nearly 45 %")
  double tolerance = 0.01;        // relative (seed step 4: 1 %)
  int max_iterations = 20;
  double eta_max = 0.9;            // eta beyond this means the placement jammed
  double itz_contact_ratio = 0.8;  // alpha (seed sec. 6.4.2, 6.5.1)
  double void_ratio = 0.04;        // (seed step 6)
  VoidBasis void_basis = VoidBasis::kSpecimenVolume;
  // Spheres no void may take, one flag per sphere (empty: none, the seed's model): those of a
  // void clearance near the specimen's surface (lab/concrete_aggregates.cpp), so that the
  // whole void ratio sits deeper inside.
  std::vector<std::uint8_t> void_spared;
};

struct EtaStep {
  double eta = 0;              // [-]
  double volume_fraction = 0;  // phi, measured [-]
  double count_fraction = 0;   // the seed's sphere-count ratio [-]
  std::size_t aggregates = 0;  // placed
  std::size_t failed = 0;      // given up by the placement
};

struct AggregateFit {
  AggregateSet aggregates;
  AggregateLabels labels;
  std::vector<EtaStep> steps;  // one per iteration; the last is the accepted one
};

struct ConcreteSpecimen {
  AggregateFit fit;
  ItzBonds itz;
  VoidSpheres voids;
  std::size_t spared_mortar = 0;        // mortar spheres flagged in ConcreteOptions::void_spared
  std::vector<std::uint8_t> bond_keep;  // itz.keep and neither sphere deleted
};

class AggregateFitError : public std::runtime_error {
 public:
  AggregateFitError(const std::string& what, std::vector<EtaStep> steps)
      : std::runtime_error(what), steps_(std::move(steps)) {}
  [[nodiscard]] const std::vector<EtaStep>& steps() const { return steps_; }

 private:
  std::vector<EtaStep> steps_;
};

// Steps 2-4: places aggregates and labels the spheres until phi meets the target.
AggregateFit fit_aggregates(std::span<const Vec3> centres, std::span<const double> radii,
                            std::span<const AggregateTemplate> templates,
                            const ConcreteOptions& options, std::uint64_t seed);

// Steps 2-6.  bond_a[j], bond_b[j]: sphere indices.  Same throws as fit_aggregates, itz_bonds
// and void_spheres.
ConcreteSpecimen make_concrete(std::span<const Vec3> centres, std::span<const double> radii,
                               std::span<const std::uint32_t> bond_a,
                               std::span<const std::uint32_t> bond_b,
                               std::span<const AggregateTemplate> templates,
                               const ConcreteOptions& options, std::uint64_t seed);

}  // namespace fragdem::genesis
