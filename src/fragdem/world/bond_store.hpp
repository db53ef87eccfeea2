// Bonds between pairs of particles, as structure-of-arrays.  A bond names its two particles by
// stable id (which survive spatial sorting) and caches their current slots; the Engine refreshes
// the slots after every reordering and keeps the bonds sorted by the lower slot so that each
// thread owns a contiguous run of them.  Bonds are only ever removed (by breakage), between
// steps, never inside the force pass.
#pragma once
#include <cstdint>
#include <span>
#include <vector>

#include "fragdem/core/vec3.hpp"

namespace fragdem::world {

class ParticleStore;

// The properties of one parallel bond (Potyondy & Cundall 2004; seed eqs. 3.5-3.7).
struct ParallelBondParams {
  double radius = 0;            // bond radius R = multiplier x min(R_a, R_b) [m]
  double kn = 0;                // normal stiffness per unit area [N/m^3]
  double ks = 0;                // shear stiffness per unit area [N/m^3]
  double tensile_strength = 0;  // sigma_c [Pa]
  double shear_strength = 0;    // tau_c [Pa]
  int type = 0;                 // index of the scenario's [[bond_type]], for outputs
};

// What a bond held when it failed (the break log, seed ch. 3 "broken bonds").
struct BondBreak {
  double time = 0;              // [s]
  long long step = 0;
  Vec3 position = Vec3::Zero(); // contact point [m]
  std::uint32_t id_a = 0, id_b = 0;
  bool tensile = true;          // failure mode: tension (sigma >= sigma_c) or shear
  double sigma = 0, tau = 0;    // max tensile and shear stress at failure [Pa]
  double energy = 0;            // strain energy released [J]
  double area = 0;              // bond cross-section pi R_b^2 [m^2]: the crack opens two faces
  int type = 0;
};

class BondStore {
 public:
  [[nodiscard]] std::size_t size() const { return id_a.size(); }
  [[nodiscard]] bool empty() const { return id_a.empty(); }
  void reserve(std::size_t n);
  // A new, unloaded bond between stable ids a and b (a != b).
  // `d` is the vector from a's centre to b's: its length is the bond's rest length.
  void add(std::uint32_t a, std::uint32_t b, const ParallelBondParams& p, const Vec3& d);
  // Removes the bonds whose flag is non-zero, keeping the order of the others.
  void remove(std::span<const std::uint8_t> flag);
  // Re-derives the slots from the stable ids and sorts by (lower slot, upper slot).
  void refresh_slots(const ParticleStore& particles);

  // Identity: stable ids, and the slots they occupy now (slot_a < slot_b after refresh_slots).
  std::vector<std::uint32_t> id_a, id_b;
  std::vector<std::uint32_t> slot_a, slot_b;
  // Properties.
  std::vector<double> radius, kn, ks, tensile_strength, shear_strength;
  std::vector<double> rest_length;  // centre distance when the bond formed [m]
  std::vector<int> type;
  // State: accumulated force and moment carried by the bond, in the frame of `normal`
  // (from a to b).  fn > 0 is tension; fs, mn (about the normal) and ms act on b, the
  // opposite on a.
  std::vector<double> fn, mn;
  std::vector<Vec3> fs, ms, normal;
};

}  // namespace fragdem::world
