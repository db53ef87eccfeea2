// Bonds between pairs of particles, as structure-of-arrays: data only (what the state means is
// bond/bond_state.hpp).  A bond names its two particles by
// stable id (which survive spatial sorting) and caches their current slots; the Engine refreshes
// the slots after every reordering and keeps the bonds sorted by the lower slot so that each
// thread owns a contiguous run of them.  Bonds are added (genesis, replacement breakage) and
// removed (breakage) only between steps, never inside the force pass; revision() counts those
// changes.
#pragma once
#include <cstdint>
#include <span>
#include <vector>

#include "fragdem/core/vec3.hpp"

namespace fragdem::world {

class ParticleStore;

// The two bond models.  A World holds bonds of one model (the bond pass is chosen once, not
// per bond).
enum class BondModel : std::uint8_t {
  kParallel,   // Potyondy & Cundall (2004), seed eqs. 3.5-3.7: bond/parallel_bond.hpp
  kSoftening,  // displacement-softening contact bond, seed sec. 6.3.1: bond/softening_bond.hpp
};

// The properties of one bond.
struct BondParams {
  // Parallel: R = multiplier x min(R_a, R_b).  Softening: the mean radius (R_a + R_b) / 2,
  // so that pi R^2 is the A0 of seed eq. 6.3.  [m]
  double radius = 0;
  // Parallel: per unit area [N/m^3].  Softening: the loading stiffnesses k_nl, k_sl [N/m].
  double kn = 0, ks = 0;
  double tensile_strength = 0;      // sigma_c, sigma_t [Pa]
  double shear_strength = 0;        // tau_c, tau [Pa]
  int type = 0;                     // index of the scenario's [[bond_type]], for outputs
  double kn_soft = 0, ks_soft = 0;  // softening stiffnesses k_ns, k_ss [N/m] (softening only)
  // Softening only: whether the contact law's tangential spring and friction act at the bonded
  // contact alongside the bond's shear spring (true), or the bond alone carries the shear
  // until it breaks (false; bond_type[].contact_shear = "off").
  bool contact_shear = true;
  BondModel model = BondModel::kParallel;
};

// What a bond held when it failed (the break log, seed ch. 3 "broken bonds").
struct BondBreak {
  double time = 0;  // [s]
  long long step = 0;
  Vec3 position = Vec3::Zero();  // contact point [m]
  std::uint32_t id_a = 0, id_b = 0;
  bool tensile =
      true;  // failure mode: tension (sigma >= sigma_c; softening: u_n reached u_f) or shear
  double sigma = 0, tau = 0;  // max tensile and shear stress at failure [Pa]
  double energy = 0;          // strain energy released [J]
  double area = 0;            // bond cross-section pi R_b^2 [m^2]: the crack opens two faces
  int type = 0;
};

class BondStore {
 public:
  [[nodiscard]] std::size_t size() const { return id_a.size(); }
  [[nodiscard]] bool empty() const { return id_a.empty(); }
  void reserve(std::size_t n);
  // A new, unloaded bond between stable ids a and b (a != b).
  // `d` is the vector from a's centre to b's: its length is the bond's rest length.
  // The first bond sets the store's model; a bond of the other model throws.
  void add(std::uint32_t a, std::uint32_t b, const BondParams& p, const Vec3& d);
  // Bond k of `src`, its properties and its state, as a bond between stable ids a and b of
  // this store (d: from a's centre to b's, for the parallel model's rest length when new).
  // With `params`, the copy keeps k's state but takes these properties (a bond re-typed after
  // genesis, as the aggregates of a concrete specimen are; the model must be the same).
  void add_copy(const BondStore& src, std::size_t k, std::uint32_t a, std::uint32_t b,
                const Vec3& d, const BondParams* params = nullptr);
  // The properties of bond k.
  [[nodiscard]] BondParams params(std::size_t k) const;
  // Removes the bonds whose flag is non-zero, keeping the order of the others.
  void remove(std::span<const std::uint8_t> flag);
  // Re-derives the slots from the stable ids and sorts by (lower slot, upper slot).
  void refresh_slots(const ParticleStore& particles);
  // Counts the changes to which bonds exist and where they sit (add, add_copy, remove,
  // refresh_slots), so that what is built from the bonds (the engine's contact-shear mask)
  // can tell that it is stale even when as many bonds were added as removed.
  [[nodiscard]] std::uint64_t revision() const { return revision_; }

  BondModel model = BondModel::kParallel;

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
  // Both models: normal (unit, from a to b, of the last step), section radius, stiffnesses and
  // strengths.  Parallel only (empty for softening): fn, mn, fs, ms, rest_length.
  std::vector<double> fn, mn;
  std::vector<Vec3> fs, ms, normal;
  // Softening only (empty for parallel): the softening stiffnesses [N/m], the damage of the
  // normal spring D_n and of the shear spring D_s, the normal opening u_n [m] and the shear
  // displacement u_s [m] of the last step.
  std::vector<double> kn_soft, ks_soft, damage, shear_damage, opening;
  std::vector<Vec3> shear_displacement;
  std::vector<std::uint8_t> contact_shear;  // BondParams::contact_shear (1: on)

  // Applies f(name, column) to every per-bond column, so that removal, sorting, reserving and
  // the checkpoint cannot forget one.
  template <class F>
  void for_each_column(F&& f) {
    columns(*this, f);
  }
  template <class F>
  void for_each_column(F&& f) const {
    columns(*this, f);
  }

 private:
  std::uint64_t revision_ = 0;
  template <class Self, class F>
  static void columns(Self& s, F& f) {
    f("id_a", s.id_a), f("id_b", s.id_b), f("slot_a", s.slot_a), f("slot_b", s.slot_b);
    f("radius", s.radius), f("kn", s.kn), f("ks", s.ks);
    f("tensile_strength", s.tensile_strength), f("shear_strength", s.shear_strength);
    f("rest_length", s.rest_length), f("type", s.type), f("fn", s.fn), f("mn", s.mn);
    f("fs", s.fs), f("ms", s.ms), f("normal", s.normal);
    f("kn_soft", s.kn_soft), f("ks_soft", s.ks_soft), f("damage", s.damage);
    f("shear_damage", s.shear_damage), f("opening", s.opening);
    f("shear_displacement", s.shear_displacement), f("contact_shear", s.contact_shear);
  }
};

}  // namespace fragdem::world
