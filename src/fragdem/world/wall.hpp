// Rigid walls: an infinite plane, a bounded disk (a platen) and a cylinder touched on its
// inside (an oedometer cell).  A wall acts on a sphere as a sphere of infinite radius and
// mass would: the contact law sees R2 = inf, m2 = inf (see contact/pair_table.hpp).
#pragma once
#include <optional>
#include <string>

#include "fragdem/core/vec3.hpp"

namespace fragdem::world {

enum class WallShape { kPlane, kDisk, kCylinder };

// A plane or disk servo moves the wall along its normal; a cylinder's servo moves its radius
// (a confining membrane, lab/triaxial): the force is then the sum of the normal contact forces.
struct WallServo {
  double target_force = 0;  // [N] compressive force the wall should exert, along -normal
  double gain = 0;          // [m/(s N)]
  double max_velocity = 0;  // [m/s]
  // > 0: the gain is this fraction over (the wall's contact stiffness x dt), so that a step
  // closes this fraction of the force error whatever the specimen's stiffness (PFC's servo,
  // Itasca 2008, "servo-control"); before any contact the wall moves at max_velocity.
  double step_fraction = 0;
};

// Geometry of a sphere-wall contact: overlap delta > 0 when touching.
struct WallContactGeometry {
  double overlap;  // delta [m]
  Vec3 normal;     // unit, from the wall towards the sphere centre
  Vec3 point;      // contact point on the wall surface [m]
};

struct Wall {
  std::string name;
  WallShape shape = WallShape::kPlane;
  Vec3 point = Vec3::Zero();  // plane point / disk centre / cylinder base centre [m]
  Vec3 normal{0, 0, 1};       // plane/disk normal, cylinder axis; unit
  double radius = 0;          // disk, cylinder [m]
  double height = 0;          // cylinder [m]
  // Disk: contact on the +normal side only, like a PFC wall's active side; a sphere pushed
  // past the disk plane is still pushed back along +normal instead of through the disk.
  bool one_sided = false;
  int material = 0;
  Vec3 velocity = Vec3::Zero();  // current translation velocity [m/s]
  double radial_velocity = 0;    // cylinder: rate of change of the radius [m/s]
  std::optional<WallServo> servo;
  bool servo_active = true;  // false: velocity-controlled until a `set` re-targets the servo
  double servo_area = 0;     // [m^2] area used to turn a target stress into a force
  std::optional<double> servo_target_stress;  // [Pa], kept to report and re-evaluate area

  Vec3 start_point = Vec3::Zero();  // for the displacement columns
  double start_radius = 0;          // cylinder: the radius its strain is measured from [m]
  Vec3 force = Vec3::Zero();        // force exerted by particles on the wall this step [N]
  // Sum of the normal contact forces pressing on the wall this step [N]: for a cylinder the
  // resultant `force` cancels around the axis, this sum gives its radial pressure.
  double normal_force_sum = 0;
  double normal_stiffness_sum = 0;  // of the same contacts: their tangent stiffness [N/m]
  Vec3 torque = Vec3::Zero();       // torque about `point` exerted by particles [N m]

  [[nodiscard]] Vec3 displacement() const { return point - start_point; }

  // The compressive force the servo controls: along -normal, or for a cylinder (whose
  // resultant cancels around the axis) the sum of the normal contact forces [N].
  [[nodiscard]] double servo_measured_force() const {
    return shape == WallShape::kCylinder ? normal_force_sum : -force.dot(normal);
  }
  // The force the servo aims at now [N] (a target stress over the current area).
  [[nodiscard]] double servo_target_force() const {
    if (!servo) return 0;
    return servo_target_stress ? *servo_target_stress * servo_area : servo->target_force;
  }

  // Velocity of the wall's surface at a contact whose normal (wall -> sphere) is `n`: the
  // translation, and for a cylinder the growth of its radius (outward, along -n).
  [[nodiscard]] Vec3 surface_velocity(const Vec3& n) const {
    return shape == WallShape::kCylinder ? Vec3(velocity - radial_velocity * n) : velocity;
  }

  // Signed separation test for a sphere (centre c, radius r).  Returns the contact geometry
  // when the sphere surface is within `reach` of the wall surface (reach = 0: touching only).
  [[nodiscard]] std::optional<WallContactGeometry> probe(const Vec3& c, double r,
                                                         double reach) const;
};

}  // namespace fragdem::world
