#include "fragdem/genesis/synthetic_aggregates.hpp"

#include <fmt/format.h>

#include <array>
#include <cmath>
#include <stdexcept>

#include "fragdem/core/random.hpp"

namespace fragdem::genesis {
namespace {

constexpr double kZingg = 2.0 / 3.0;  // Zingg 1935 class threshold
constexpr double kLongAxis = 10.0;    // a [mm]
constexpr int kMaxAttempts = 50;
constexpr std::array<ZinggClass, 10> kPattern = {
    ZinggClass::kEquant, ZinggClass::kElongated, ZinggClass::kEquant,    ZinggClass::kFlat,
    ZinggClass::kEquant, ZinggClass::kBladed,    ZinggClass::kElongated, ZinggClass::kEquant,
    ZinggClass::kFlat,   ZinggClass::kEquant};

struct Range {
  double lo, hi;
};
struct ClassBox {
  Range ei, fi;
};
ClassBox class_box(ZinggClass c) {
  switch (c) {
    case ZinggClass::kEquant:
      return {{0.70, 0.95}, {0.70, 0.95}};
    case ZinggClass::kElongated:
      return {{0.45, 0.62}, {0.70, 0.92}};
    case ZinggClass::kFlat:
      return {{0.70, 0.92}, {0.40, 0.60}};
    case ZinggClass::kBladed:
      return {{0.48, 0.62}, {0.45, 0.60}};
  }
  return {{0.7, 0.95}, {0.7, 0.95}};
}

double draw(std::mt19937_64& rng, Range r) { return r.lo + (r.hi - r.lo) * uniform01(rng); }

Vec3 unit_vector(std::mt19937_64& rng) {
  for (;;) {  // rejection from the cube: uniform on the sphere
    const Vec3 v(2 * uniform01(rng) - 1, 2 * uniform01(rng) - 1, 2 * uniform01(rng) - 1);
    const double n2 = v.squaredNorm();
    if (n2 > 1e-6 && n2 <= 1) return v / std::sqrt(n2);
  }
}

SyntheticAggregate one_shape(std::mt19937_64& rng, ZinggClass target) {
  SyntheticAggregate s;
  s.target = target;
  const ClassBox box = class_box(target);
  s.drawn_elongation = draw(rng, box.ei);
  s.drawn_flatness = draw(rng, box.fi);
  const double a = kLongAxis, b = s.drawn_elongation * a, c = s.drawn_flatness * b;

  std::array<Vec3, 8> centre;
  std::array<double, 8> amp{}, width{};
  for (std::size_t j = 0; j < centre.size(); ++j) {
    centre[j] = unit_vector(rng);
    amp[j] = draw(rng, {-0.12, 0.12});
    width[j] = draw(rng, {0.3, 0.6});
  }
  const int n = 400 + static_cast<int>(300 * uniform01(rng));
  s.cloud.reserve(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    const Vec3 u = unit_vector(rng);
    double r = 1 + draw(rng, {-0.01, 0.01});
    for (std::size_t j = 0; j < centre.size(); ++j) {
      r += amp[j] * std::exp(-(1 - u.dot(centre[j])) / (width[j] * width[j]));
    }
    s.cloud.emplace_back(r * a * u.x(), r * b * u.y(), r * c * u.z());
  }
  s.cuts = 5 + static_cast<int>(6 * uniform01(rng));
  for (int k = 0; k < s.cuts; ++k) {
    const Vec3 nrm = unit_vector(rng);
    double support = -1e300;
    for (const Vec3& p : s.cloud) support = std::max(support, p.dot(nrm));
    const double h = support * draw(rng, {0.70, 0.90});
    for (Vec3& p : s.cloud) {
      const double over = p.dot(nrm) - h;
      if (over > 0) p -= over * nrm;
    }
  }
  s.shape = make_aggregate_template(s.cloud, "");
  return s;
}

}  // namespace

std::string_view zingg_name(ZinggClass c) {
  switch (c) {
    case ZinggClass::kEquant:
      return "equant";
    case ZinggClass::kElongated:
      return "elongated";
    case ZinggClass::kFlat:
      return "flat";
    case ZinggClass::kBladed:
      return "bladed";
  }
  return "?";
}

ZinggClass zingg_class(double elongation, double flatness) {
  if (elongation >= kZingg) return flatness >= kZingg ? ZinggClass::kEquant : ZinggClass::kFlat;
  return flatness >= kZingg ? ZinggClass::kElongated : ZinggClass::kBladed;
}

std::vector<SyntheticAggregate> synthetic_aggregates(int count, std::uint64_t seed) {
  if (count < 1) throw std::invalid_argument("synthetic_aggregates: count must be >= 1");
  auto rng = random_stream(seed, "synthetic aggregates");
  std::vector<SyntheticAggregate> out;
  out.reserve(static_cast<std::size_t>(count));
  for (int k = 0; k < count; ++k) {
    const ZinggClass target = kPattern[static_cast<std::size_t>(k) % kPattern.size()];
    SyntheticAggregate s;
    for (int attempt = 1; attempt <= kMaxAttempts; ++attempt) {
      s = one_shape(rng, target);
      s.attempts = attempt;
      if (zingg_class(s.shape.elongation(), s.shape.flatness()) == target) break;
    }
    s.name = fmt::format("granite_{:02d}", k + 1);
    s.shape.name = s.name;
    out.push_back(std::move(s));
  }
  return out;
}

}  // namespace fragdem::genesis
