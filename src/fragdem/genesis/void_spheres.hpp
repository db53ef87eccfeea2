// Voids of concrete (seed sec. 6.3.3, step 6: "An estimated void ratio of 4 % is used in our
// model"): whole mortar spheres are deleted, in a uniformly random order, until their volume
// reaches the target V_void = void_ratio * V_ref.  Mortar only: entrapped air sits in the cement
// paste, not in the rock.  The sphere that crosses the target is deleted only if that leaves the
// deleted volume nearer the target, so |deleted - target| <= half the volume of one sphere.
// V_ref is the specimen volume by default (a void ratio is a share of the concrete's volume),
// or the total sphere volume (VoidBasis::kSphereVolume: a share of the modelled solid, for
// packings whose porosity is to be read as material).
// Spheres flagged in `spared` are never deleted (a void clearance, lab/concrete_aggregates.cpp:
// the seed spares none); the draws then run over the others only.  No flag at all, or an empty
// span, draws exactly as before the clearance existed.
// A deleted sphere takes its bonds with it; the caller removes them (see concrete_specimen.hpp).
// Draws: random_stream(seed, "voids").
#pragma once
#include <cstdint>
#include <span>
#include <vector>

namespace fragdem::genesis {

enum class VoidBasis { kSpecimenVolume, kSphereVolume };

struct VoidSpheres {
  std::vector<std::uint32_t> deleted;    // sphere indices, in deletion order
  std::vector<std::uint8_t> is_deleted;  // per sphere
  double target_volume = 0;              // V_void [m^3]
  double deleted_volume = 0;             // [m^3]
};

// Deletes mortar spheres (labels[i] < 0, spared[i] == 0) up to target_volume [m^3] >= 0.
// Throws std::invalid_argument for unequal lengths or a bad target, and std::runtime_error when
// the eligible mortar holds less volume than the target.
VoidSpheres void_spheres(std::span<const double> radii, std::span<const std::int32_t> labels,
                         double target_volume, std::uint64_t seed,
                         std::span<const std::uint8_t> spared = {});

}  // namespace fragdem::genesis
