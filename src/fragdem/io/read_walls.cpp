// [[wall]]: plane, disk or cylinder, with an imposed velocity or a servo.
#include <fmt/format.h>

#include <cmath>

#include "fragdem/io/scenario_sections.hpp"

namespace fragdem::io {
namespace {

WallShape shape_of(const std::string& s) {
  if (s == "disk") return WallShape::kDisk;
  if (s == "cylinder") return WallShape::kCylinder;
  return WallShape::kPlane;
}

// A direction: non-zero, returned normalised.
std::optional<Vec3> read_direction(const TableReader& r, std::string_view key) {
  auto v = r.vector(key);
  if (!v) return std::nullopt;
  if (v->norm() == 0 || !std::isfinite(v->norm())) {
    r.report(key,
             fmt::format("zero-length {}; expected a non-zero direction such as [0, 0, 1]", key));
    return std::nullopt;
  }
  return v->normalized();
}

std::optional<ServoConfig> read_servo(const TableReader& wall) {
  const auto s = wall.subtable("servo");
  if (!s) return std::nullopt;
  ServoConfig servo;
  servo.target_force = s->quantity("target_force");
  servo.target_stress = s->quantity("target_stress");
  if (s->has("target_force") && s->has("target_stress"))
    s->report("target_stress", "both target_force and target_stress given; expected exactly one");
  if (!s->has("target_force") && !s->has("target_stress"))
    s->issues().add(s->where(), s->path(),
                    "no target; expected exactly one of `target_force` (a force, e.g. \"10 N\") or "
                    "`target_stress` (a pressure, e.g. \"1 MPa\")");
  if (auto v = s->quantity("gain")) servo.gain = *v;
  if (auto v = s->quantity("max_velocity")) servo.max_velocity = *v;
  servo.area = s->quantity("area");
  return servo;
}

}  // namespace

void read_walls(const TableReader& root, ReadContext& c) {
  for (auto r : entries(root, "wall")) {
    WallConfig w;
    w.where = r.where();
    if (auto v = r.string("name")) {
      w.name = *v;
      c.walls.add(r, "name", *v);
    }
    if (auto v = r.string("material")) {
      c.materials.check(r, "material", *v);
      w.material = *v;
    }
    if (auto v = r.vector("velocity")) w.velocity = *v;
    const auto shape = r.choice("shape");
    if (shape) {
      w.shape = shape_of(*shape);
      r.set_kind(*shape);
    }
    if (r.has("point") && r.has("center")) {
      r.report("center",
               "both `center` and `point` given (center is an alias of point); expected one");
    } else if (r.has("center")) {
      if (auto v = r.vector("center")) w.point = *v;
    } else if (r.has("point")) {
      if (auto v = r.vector("point")) w.point = *v;
    } else if (shape) {
      const char* key = w.shape == WallShape::kPlane ? "point" : "center";
      c.issues.add(
          r.where(), r.key_path(key),
          fmt::format("missing required key `{}`; expected a position vector, e.g. [0, 0, 0]",
                      key));
    }
    if (!shape) {
      c.scenario.walls.push_back(std::move(w));
      continue;  // the shape-specific keys cannot be judged
    }
    const bool cylinder = w.shape == WallShape::kCylinder;
    if (auto v = read_direction(r, cylinder ? "axis" : "normal")) w.normal = *v;
    if (w.shape != WallShape::kPlane) {
      if (auto v = r.quantity("radius")) w.radius = *v;
    }
    if (cylinder) {
      if (auto v = r.quantity("height")) w.height = *v;
    } else if (r.has("servo")) {
      w.servo = read_servo(r);
    }
    c.scenario.walls.push_back(std::move(w));
  }
}

}  // namespace fragdem::io
