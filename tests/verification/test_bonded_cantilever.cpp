// A clamped chain of bonded balls is a beam (REFERENCES.md sec. 9): with bonds of length
// l = 2R between ball centres, bending stiffness EI = kn I l and shear stiffness
// kappa G A = ks A l.  Under its own weight, lumped at the ball centres x_k = k l (k = 1..N,
// ball 0 clamped), Timoshenko beam theory gives the tip deflection as the sum over point loads
//   delta = sum_k P [x_k^2 (3 L - x_k) / (6 EI) + x_k / (kappa G A)],   L = N l, P = m g.
// The chain settles under local damping; the static tip deflection must match within 5 %.
#include <gtest/gtest.h>

#include "bond_harness.hpp"

using namespace fragdem;

TEST(BondedCantilever, TipDeflectionUnderOwnWeightMatchesBeamTheory) {
  verification::BondCase c;
  c.local_damping = 0.7;
  world::World w;
  w.materials.push_back(c.material());
  const int n = 20;  // bonds; 21 balls
  const double l = 2 * c.radius;
  std::vector<std::uint32_t> ids;
  for (int k = 0; k <= n; ++k)
    ids.push_back(verification::add_ball(w, c, Vec3(k * l, 0, 0), k == 0));
  for (int k = 0; k < n; ++k) verification::bond(w, c, ids[k], ids[k + 1]);
  const double g = 100.0;  // [m/s^2]: a deflection of ~1e-3 L keeps the beam linear
  w.gravity = Vec3(0, 0, -g);
  engine::EngineOptions o;
  o.threads = 1;
  engine::Engine e(w, o);  // dt auto: includes the bonds' stiffness
  e.initialise();
  for (int s = 0; s < 400000; ++s) {
    e.step(s % 1000 == 0);
    if (s > 10000 && s % 1000 == 0 && e.diagnostics().unbalanced_force_ratio() < 1e-7) break;
  }
  ASSERT_LT(e.diagnostics().unbalanced_force_ratio(), 1e-5) << "the chain did not settle";

  const double ei = c.bond.kn * c.inertia() * l;
  const double kga = c.bond.ks * c.area() * l;
  const double length = n * l;
  const double load = c.mass() * g;
  double expected = 0;
  for (int k = 1; k <= n; ++k) {
    const double x = k * l;
    expected += load * (x * x * (3 * length - x) / (6 * ei) + x / kga);
  }
  const double tip = -w.particles.x[w.particles.slot_of(ids[n])].z();
  EXPECT_NEAR(tip, expected, 0.05 * expected)
      << "Euler-Bernoulli part alone: " << load * n * std::pow(length, 3) / (8 * ei);
  EXPECT_EQ(w.bonds.size(), static_cast<std::size_t>(n));
}
