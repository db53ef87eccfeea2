// The values of a material its laws derive from what the scenario gave: either modulus from the
// other through G = E / (2 (1 + nu)), k_s = k_n when only k_n is given, and whether a linear
// law takes its springs from the moduli (k_n = 4 R E per ball, seed eq. 6.6).
#pragma once
#include "fragdem/world/material.hpp"

namespace fragdem::contact {

// `m` as read (NaN where not given) -> the material the contact laws use.
world::Material complete_material(world::Material m);

}  // namespace fragdem::contact
