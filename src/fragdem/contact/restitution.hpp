// Damping ratio zeta that makes a contact law return a prescribed coefficient of restitution e.
//
// Both laws damp the normal (and tangential) motion with a dashpot  F_d = -2 zeta sqrt(m* S) v,
// where S is the contact's current tangent stiffness and m* the effective mass.
//
// Linear spring-dashpot (S = k_n constant): the damped oscillator gives the closed form
//   e = exp(-pi zeta / sqrt(1 - zeta^2))  =>  zeta = -ln e / sqrt(pi^2 + ln^2 e)
// (e.g. Schwager & Poeschel 2007, Granular Matter 9:465; Chung & Ooi 2011 test 3).
//
// Hertz (S = 2 E* sqrt(R* delta)): the dashpot grows with delta^(1/4), which makes e independent
// of the impact velocity (Tsuji, Tanaka & Ishida 1992, Powder Technol. 71:239).  The usual closed
// form zeta = sqrt(5/6) (-ln e)/sqrt(pi^2 + ln^2 e) (Antypov & Elliott 2011) is an approximation
// that misses e by up to a few percent at low e.  We instead solve the dimensionless impact
//     xi'' = -xi^(3/2) - 2 sqrt(3/2) zeta xi^(1/4) xi',   xi(0) = 0, xi'(0) = 1
// (a change of variables of m* delta'' = -(4/3)E* sqrt(R*) delta^(3/2) - 2 zeta sqrt(m* S) delta')
// and invert e(zeta) = -xi'(t_end) by bisection, so that the prescribed e is recovered exactly
// up to the time step error of the simulation itself.  The contact ends when the overlap
// returns to zero; the total normal force is not clipped at zero (documented in the model
// reference), which is the assumption under which both relations hold.
#pragma once

namespace fragdem::contact {

// zeta for the linear spring-dashpot; e in (0, 1].
double linear_damping_ratio(double restitution);

// zeta for the Hertz law with the Tsuji-type dashpot; e in (0, 1].
double hertz_damping_ratio(double restitution);

// The restitution the Hertz dashpot gives for a damping ratio (the forward map, for tests).
double hertz_restitution(double damping_ratio);

}  // namespace fragdem::contact
