// The law of a pair chosen at run time, from its PairParams: the force loop uses it only when
// the materials of a world mix laws (or under density scaling); wall contacts (few) and the
// read-only energy pass always do.
#pragma once
#include "fragdem/contact/hertz_mindlin.hpp"
#include "fragdem/contact/linear.hpp"

namespace fragdem::contact {

struct MixedLaw {
  [[gnu::always_inline]] static ElasticResponse elastic(const PairParams& p, double overlap,
                                                        double r_eff) {
    return p.law == world::LawKind::kLinear ? Linear::elastic(p, overlap, r_eff)
                                            : HertzMindlin::elastic(p, overlap, r_eff);
  }
  [[gnu::always_inline]] static double tangential_stiffness(const PairParams& p, double overlap,
                                                            double r_eff) {
    return p.law == world::LawKind::kLinear ? Linear::tangential_stiffness(p, overlap, r_eff)
                                            : HertzMindlin::tangential_stiffness(p, overlap, r_eff);
  }
  static double critical_step(const world::Material& m, double radius, double mass,
                              const PairParams& p) {
    return p.law == world::LawKind::kLinear ? Linear::critical_step(m, radius, mass, p)
                                            : HertzMindlin::critical_step(m, radius, mass, p);
  }
};

}  // namespace fragdem::contact
