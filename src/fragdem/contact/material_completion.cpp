#include "fragdem/contact/material_completion.hpp"

#include <cmath>

namespace fragdem::contact {

world::Material complete_material(world::Material m) {
  const bool young = !std::isnan(m.young), shear = !std::isnan(m.shear_modulus);
  const bool kn = !std::isnan(m.kn), ks = !std::isnan(m.ks);
  if (young && !shear) m.shear_modulus = m.young / (2.0 * (1.0 + m.poisson));
  if (!young && shear) m.young = 2.0 * (1.0 + m.poisson) * m.shear_modulus;
  if (!young && !shear) m.young = m.shear_modulus = 0.0;
  if (!kn) m.kn = 0.0;
  if (!ks) m.ks = m.kn;
  m.stiffness_from_moduli = m.law == world::LawKind::kLinear && !kn && (young || shear);
  return m;
}

}  // namespace fragdem::contact
