// Fragment templates: geometry and derivations in fragment_templates.hpp.
#include "fragdem/breakage/fragment_templates.hpp"

#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace fragdem::breakage {
namespace {

constexpr double kPi = std::numbers::pi;

// Half label of a sphere centre (header: z sign, ties on the plane broken by x, then y).
int half_of(const Vec3& c) {
  if (c.z() != 0) return c.z() > 0 ? 0 : 1;
  if (c.x() != 0) return c.x() > 0 ? 0 : 1;
  return c.y() > 0 ? 0 : 1;
}

void add_sphere(FragmentTemplate& t, const Vec3& centre, double radius) {
  t.spheres.push_back({centre, radius, half_of(centre)});
}

// Sum r^3, and for bonded templates every touching pair inside one fragment as a bond.
FragmentTemplate finish(FragmentTemplate t, bool bonded) {
  t.bonded = bonded;
  t.volume_ratio = 0;
  for (const TemplateSphere& s : t.spheres) t.volume_ratio += s.radius * s.radius * s.radius;
  const int n = static_cast<int>(t.spheres.size());
  if (bonded) {
    for (int i = 0; i < n; ++i) {
      for (int j = i + 1; j < n; ++j) {
        const TemplateSphere& a = t.spheres[i];
        const TemplateSphere& b = t.spheres[j];
        // Spheres of the two halves touch across the plane too; a bond there would glue the
        // halves back together, so bonds stay inside one fragment.
        if (a.fragment != b.fragment) continue;
        const double gap = (a.centre - b.centre).norm() - a.radius - b.radius;
        if (gap < kTouchingGap) t.bonds.emplace_back(i, j);
      }
    }
    t.fragments = 2;
  } else {
    t.fragments = n;
  }
  return t;
}

FragmentTemplate hybrid17() {
  FragmentTemplate t;
  t.name = "hybrid17";
  const double a = 0.5;    // central sphere, centre (0, 0, 1/2)
  const double r1 = 0.25;  // ring 1, tangent to plane, mother and centre
  const double rho1 = 1 / std::numbers::sqrt2;
  const double k = 1 + 1 / std::numbers::sqrt2;  // 2 cos^2(pi/8)
  const double r2 = (1 + 2 * k - 2 * std::sqrt(k * (k - 1))) / (1 + 8 * k);
  const double z2 = 1 - 3 * r2;  // from tangency to the mother and the centre
  const double rho2 = (1 - r2) / std::sqrt(k);
  for (const double side : {1.0, -1.0}) {  // half 0, then its mirror: same sphere order
    add_sphere(t, {0, 0, side * a}, a);
    for (int i = 0; i < 8; ++i) {
      const double phi = i * kPi / 4;
      add_sphere(t, {rho1 * std::cos(phi), rho1 * std::sin(phi), side * r1}, r1);
    }
    for (int i = 0; i < 8; ++i) {
      const double phi = (i + 0.5) * kPi / 4;
      add_sphere(t, {rho2 * std::cos(phi), rho2 * std::sin(phi), side * z2}, r2);
    }
  }
  return finish(std::move(t), true);
}

FragmentTemplate mcdowell_de_bono() {
  FragmentTemplate t;
  t.name = "mcdowell_de_bono";
  const double r = std::cbrt(0.5);  // 2^(-1/3): two spheres hold the mother's volume
  add_sphere(t, {0, 0, 1 - r}, r);
  add_sphere(t, {0, 0, -(1 - r)}, r);
  return finish(std::move(t), false);
}

FragmentTemplate lobo_guerrero() {
  FragmentTemplate t;
  t.name = "lobo_guerrero";
  for (const double z : {0.5, -0.5}) add_sphere(t, {0, 0, z}, 0.5);
  for (const double x : {2.0 / 3, -2.0 / 3}) add_sphere(t, {x, 0, 0}, 1.0 / 3);
  for (const double z : {0.5, -0.5}) {
    for (const double x : {2.0 / 3, -2.0 / 3}) add_sphere(t, {x, 0, z}, 1.0 / 6);
  }
  return finish(std::move(t), false);
}

FragmentTemplate ciantia14() {
  FragmentTemplate t;
  t.name = "ciantia14";
  const double r1 = 1 / (1 + std::numbers::sqrt2);
  const double d1 = 1 - r1;
  const double s = 2 * d1 / std::numbers::sqrt3;
  const double r2 = (1 + d1 * d1 - r1 * r1 - s) / (2 + 2 * r1 - s);
  const double t2 = (1 - r2) / std::numbers::sqrt3;  // each coordinate of a diagonal centre
  for (int axis = 0; axis < 3; ++axis) {
    for (const double sign : {1.0, -1.0}) {
      Vec3 c = Vec3::Zero();
      c[axis] = sign * d1;
      add_sphere(t, c, r1);
    }
  }
  for (const double z : {t2, -t2}) {
    for (const double y : {t2, -t2}) {
      for (const double x : {t2, -t2}) add_sphere(t, {x, y, z}, r2);
    }
  }
  return finish(std::move(t), false);
}

}  // namespace

std::optional<TemplateKind> parse_template_kind(std::string_view name) {
  if (name == "hybrid17") return TemplateKind::kHybrid17;
  if (name == "mcdowell_de_bono") return TemplateKind::kMcDowellDeBono2;
  if (name == "lobo_guerrero") return TemplateKind::kLoboGuerrero8;
  if (name == "ciantia14") return TemplateKind::kCiantia14;
  return std::nullopt;
}

std::string template_kind_name(TemplateKind kind) {
  switch (kind) {
    case TemplateKind::kHybrid17:
      return "hybrid17";
    case TemplateKind::kMcDowellDeBono2:
      return "mcdowell_de_bono";
    case TemplateKind::kLoboGuerrero8:
      return "lobo_guerrero";
    case TemplateKind::kCiantia14:
      return "ciantia14";
  }
  throw std::invalid_argument("template_kind_name: unknown TemplateKind");
}

const FragmentTemplate& fragment_template(TemplateKind kind) {
  static const std::array<FragmentTemplate, 4> kTemplates = {hybrid17(), mcdowell_de_bono(),
                                                             lobo_guerrero(), ciantia14()};
  switch (kind) {
    case TemplateKind::kHybrid17:
      return kTemplates[0];
    case TemplateKind::kMcDowellDeBono2:
      return kTemplates[1];
    case TemplateKind::kLoboGuerrero8:
      return kTemplates[2];
    case TemplateKind::kCiantia14:
      return kTemplates[3];
  }
  throw std::invalid_argument("fragment_template: unknown TemplateKind");
}

std::vector<PlacedSphere> place_template(const FragmentTemplate& tmpl, const Vec3& mother_centre,
                                         double mother_radius, const Vec3& plane_normal,
                                         const Vec3& plane_axis) {
  if (!mother_centre.allFinite() || !plane_normal.allFinite() || !plane_axis.allFinite()) {
    throw std::invalid_argument("place_template: non-finite centre, normal or axis");
  }
  if (!(mother_radius > 0) || !std::isfinite(mother_radius)) {
    throw std::invalid_argument("place_template: mother_radius must be > 0 and finite");
  }
  const double normal_length = plane_normal.norm();
  if (!(normal_length > 0)) throw std::invalid_argument("place_template: zero plane_normal");
  const Vec3 ez = plane_normal / normal_length;
  // Gram-Schmidt: only the in-plane part of the axis matters; a caller's axis slightly off the
  // plane (rounding in the plane rule) is thus accepted, an axis along the normal is not.
  const Vec3 in_plane = plane_axis - plane_axis.dot(ez) * ez;
  const double in_plane_length = in_plane.norm();
  if (!(in_plane_length > 1e-9 * plane_axis.norm())) {
    throw std::invalid_argument(
        "place_template: plane_axis is zero or parallel to plane_normal (degenerate frame)");
  }
  const Vec3 ex = in_plane / in_plane_length;
  const Vec3 ey = ez.cross(ex);  // right-handed: x, y, z map to ex, ey, ez
  Mat3 q;
  q.col(0) = ex;
  q.col(1) = ey;
  q.col(2) = ez;
  std::vector<PlacedSphere> out;
  out.reserve(tmpl.spheres.size());
  for (const TemplateSphere& s : tmpl.spheres) {
    out.push_back(
        {mother_centre + mother_radius * (q * s.centre), mother_radius * s.radius, s.fragment});
  }
  return out;
}

}  // namespace fragdem::breakage
