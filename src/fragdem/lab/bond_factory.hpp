// Turns a [[bond_type]] into the properties of individual bonds (parallel or softening): the
// bond radius from the two balls, stiffness given directly or from moduli, and per-bond
// strengths drawn from the type's distribution with a seeded stream (the same bonds get the
// same strengths in every run).
#pragma once
#include <random>

#include "fragdem/io/scenario.hpp"
#include "fragdem/world/bond_store.hpp"

namespace fragdem::lab {

class BondFactory {
 public:
  BondFactory(const io::BondTypeConfig& type, int type_index, std::uint64_t seed);
  // Properties of one new bond between balls of radii ra and rb.
  world::BondParams make(double ra, double rb);

 private:
  world::BondParams make_softening(double ra, double rb);
  double shear_softening_stiffness(const world::BondParams& p, double area,
                                   double fracture_energy) const;
  double draw(double mean);
  io::BondTypeConfig t_;
  int index_ = 0;
  std::mt19937_64 rng_;
};

}  // namespace fragdem::lab
