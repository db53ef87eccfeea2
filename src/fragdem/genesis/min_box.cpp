#include "fragdem/genesis/min_box.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <vector>

namespace fragdem::genesis {
namespace {

constexpr double kFirstStep = std::numbers::pi / 180.0;  // [rad]
constexpr double kLastStep = 1e-7;                       // [rad]

struct Span1 {
  double lo, hi;
};
Span1 span_along(std::span<const Vec3> p, const Vec3& u) {
  Span1 s{p[0].dot(u), p[0].dot(u)};
  for (const Vec3& q : p) {
    const double t = q.dot(u);
    s.lo = std::min(s.lo, t);
    s.hi = std::max(s.hi, t);
  }
  return s;
}

double box_volume(std::span<const Vec3> p, const Mat3& axes) {
  double v = 1;
  for (int k = 0; k < 3; ++k) {
    const Span1 s = span_along(p, axes.col(k));
    v *= s.hi - s.lo;
  }
  return v;
}

// Convex hull of 2-D points, counter-clockwise (Andrew's monotone chain).
std::vector<Eigen::Vector2d> hull_2d(std::vector<Eigen::Vector2d> p) {
  std::sort(p.begin(), p.end(), [](const auto& a, const auto& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  const auto cross = [](const auto& o, const auto& a, const auto& b) {
    return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
  };
  std::vector<Eigen::Vector2d> h(2 * p.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && cross(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  for (std::size_t i = p.size() - 1, t = k + 1; i-- > 0;) {
    while (k >= t && cross(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  h.resize(k > 1 ? k - 1 : k);
  return h;
}

// Best box with one axis n: the points projected on the plane normal to n, and the rectangle of
// least area around them, which has a side along an edge of their convex hull (Freeman & Shapira
// 1975, Commun. ACM 18(7):409-413), tried edge by edge.
void box_about(std::span<const Vec3> p, const Vec3& n, Mat3& best, double& best_volume) {
  const Vec3 e1 = n.unitOrthogonal();
  const Vec3 e2 = n.cross(e1);
  std::vector<Eigen::Vector2d> q(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) q[i] = {p[i].dot(e1), p[i].dot(e2)};
  const auto h = hull_2d(std::move(q));
  if (h.size() < 3) return;
  const Span1 sn = span_along(p, n);
  for (std::size_t i = 0; i < h.size(); ++i) {
    const Eigen::Vector2d u = (h[(i + 1) % h.size()] - h[i]).normalized(), w(-u.y(), u.x());
    double lo_u = 1e300, hi_u = -1e300, lo_w = 1e300, hi_w = -1e300;
    for (const auto& x : h) {
      lo_u = std::min(lo_u, x.dot(u));
      hi_u = std::max(hi_u, x.dot(u));
      lo_w = std::min(lo_w, x.dot(w));
      hi_w = std::max(hi_w, x.dot(w));
    }
    const double v = (sn.hi - sn.lo) * (hi_u - lo_u) * (hi_w - lo_w);
    if (v < best_volume) {
      best_volume = v;
      best << n, u.x() * e1 + u.y() * e2, w.x() * e1 + w.y() * e2;
    }
  }
}

}  // namespace

OrientedBox min_volume_box(std::span<const Vec3> points, std::span<const Vec3> facet_normals) {
  Vec3 mean = Vec3::Zero();
  for (const Vec3& q : points) mean += q;
  mean /= static_cast<double>(points.size());
  Mat3 cov = Mat3::Zero();
  for (const Vec3& q : points) cov += (q - mean) * (q - mean).transpose();
  Mat3 best = Eigen::SelfAdjointEigenSolver<Mat3>(cov).eigenvectors();
  double best_volume = box_volume(points, best);
  for (const Vec3& n : facet_normals) box_about(points, n, best, best_volume);

  // Pattern search: small rotations about the current box axes.
  for (double step = kFirstStep; step > kLastStep;) {
    bool improved = false;
    for (int k = 0; k < 3; ++k) {
      for (const double sign : {1.0, -1.0}) {
        const Mat3 trial = Eigen::AngleAxisd(sign * step, best.col(k)).toRotationMatrix() * best;
        const double v = box_volume(points, trial);
        if (v < best_volume) {
          best_volume = v;
          best = trial;
          improved = true;
        }
      }
    }
    if (!improved) step *= 0.5;
  }

  std::array<int, 3> order{0, 1, 2};
  std::array<Span1, 3> spans{};
  for (int k = 0; k < 3; ++k) spans[k] = span_along(points, best.col(k));
  std::sort(order.begin(), order.end(),
            [&](int a, int b) { return spans[a].hi - spans[a].lo < spans[b].hi - spans[b].lo; });
  OrientedBox box;
  for (int k = 0; k < 3; ++k) {
    const int j = order[k];
    box.axes.col(k) = best.col(j);
    box.extents[k] = spans[j].hi - spans[j].lo;
    box.centre += 0.5 * (spans[j].lo + spans[j].hi) * best.col(j);
  }
  if (box.axes.determinant() < 0) box.axes.col(0) = -box.axes.col(0);
  return box;
}

}  // namespace fragdem::genesis
