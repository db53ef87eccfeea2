// The bead box of the resume tests: 150 Hertz beads with friction and damping, dropped under
// gravity and pressed by a servo platen, so that every piece of state a checkpoint must carry
// (tangential springs, wall servo, ledger, stage origin) is exercised.  As scenario text.
#pragma once
#include <string>

namespace fragdem::test_support {

// `press_steps`: the length of the second stage; `extra`: TOML appended (after [output], so
// it may add output keys, or open tables of its own).
inline std::string bead_box_scenario(long long press_steps = 1500, const std::string& extra = "") {
  return R"(
[run]
name = "resume"
gravity = "0 0 -9.81 m/s^2"
dt = "2e-5 s"
threads = 1
[[material]]
name = "bead"
density = "2500 kg/m^3"
young = "10 MPa"
poisson = 0.25
friction = 0.4
restitution = 0.5
local_damping = 0.05
[[generate]]
kind = "lattice"
material = "bead"
radius = "1 mm"
spacing = "2.1 mm"
count = [5, 5, 6]
origin = "1.2 1.2 1.2 mm"
jitter = 0.04
[[wall]]
name = "floor"
shape = "plane"
point = [0, 0, 0]
normal = [0, 0, 1]
material = "bead"
[[wall]]
name = "x0"
shape = "plane"
point = [0, 0, 0]
normal = [1, 0, 0]
material = "bead"
[[wall]]
name = "y0"
shape = "plane"
point = [0, 0, 0]
normal = [0, 1, 0]
material = "bead"
[[wall]]
name = "x1"
shape = "plane"
point = "11.4 0 0 mm"
normal = [-1, 0, 0]
material = "bead"
[[wall]]
name = "y1"
shape = "plane"
point = "0 11.4 0 mm"
normal = [0, -1, 0]
material = "bead"
[[wall]]
name = "top"
shape = "plane"
point = "0 0 16 mm"
normal = [0, 0, -1]
material = "bead"
servo = { target_force = "0.05 N", gain = 0.5, max_velocity = "0.2 m/s" }
[[stage]]
name = "fall"
until = { steps = 1500 }
set = { "wall.top.velocity" = "0 0 0 m/s" }
[[stage]]
name = "press"
until = { steps = )" +
         std::to_string(press_steps) + R"( }
set = { "wall.top.servo.target_force" = "0.05 N" }
[output]
history_every = 10
probes = [3]
)" + extra;
}

}  // namespace fragdem::test_support
