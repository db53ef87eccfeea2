// Fragment templates (seed sec. 4.4 and 2.4.2): every claimed tangency, containment and
// non-overlap is re-checked from sphere distances, volume ratios against hand-derived values,
// and place_template() against the properties of a rigid motion plus scaling.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <queue>
#include <random>
#include <set>
#include <stdexcept>
#include <vector>

#include "fragdem/breakage/fragment_templates.hpp"

namespace fragdem::breakage {
namespace {

constexpr double kTol = 1e-12;  // tangency / containment tolerance in units of the mother radius

const TemplateKind kAllKinds[] = {TemplateKind::kHybrid17, TemplateKind::kMcDowellDeBono2,
                                  TemplateKind::kLoboGuerrero8, TemplateKind::kCiantia14};

double gap(const TemplateSphere& a, const TemplateSphere& b) {
  return (a.centre - b.centre).norm() - a.radius - b.radius;
}

// Gap to the mother's surface from inside: 0 when internally tangent.
double mother_gap(const TemplateSphere& s) { return 1 - s.centre.norm() - s.radius; }

int count_touching(const std::vector<TemplateSphere>& spheres, int i) {
  int n = 0;
  for (int j = 0; j < static_cast<int>(spheres.size()); ++j) {
    if (j != i && std::abs(gap(spheres[i], spheres[j])) < kTol) ++n;
  }
  return n;
}

TEST(FragmentTemplates, VolumeRatioIsSumOfCubesAndTheStatedValue) {
  // Independent values: hybrid from a numerical Newton solve of the ring-2 tangency equations
  // (done separately: r2 = 0.1512497359734782), the others from the published radii.
  const double hybrid = 2 * (0.125 + 8 * 0.015625 + 8 * std::pow(0.1512497359734782, 3));
  const double expected[] = {hybrid, 1.0, 2.0 / 8 + 2.0 / 27 + 4.0 / 216, 0.52386};
  const double tolerance[] = {1e-12, 1e-14, 1e-14, 1e-5};
  for (int k = 0; k < 4; ++k) {
    const FragmentTemplate& t = fragment_template(kAllKinds[k]);
    double sum = 0;
    for (const TemplateSphere& s : t.spheres) sum += std::pow(s.radius, 3);
    EXPECT_NEAR(t.volume_ratio, sum, 1e-14) << t.name;
    EXPECT_NEAR(t.volume_ratio, expected[k], tolerance[k]) << t.name;
  }
  EXPECT_NEAR(hybrid, 0.555361, 1e-6);
}

TEST(FragmentTemplates, AllSpheresInsideTheMother) {
  for (const TemplateKind kind : kAllKinds) {
    for (const TemplateSphere& s : fragment_template(kind).spheres) {
      EXPECT_GE(mother_gap(s), -kTol) << fragment_template(kind).name;
      EXPECT_GT(s.radius, 0);
    }
  }
}

TEST(FragmentTemplates, NoInternalOverlapExceptMcDowellsPublishedPair) {
  for (const TemplateKind kind :
       {TemplateKind::kHybrid17, TemplateKind::kLoboGuerrero8, TemplateKind::kCiantia14}) {
    const auto& s = fragment_template(kind).spheres;
    for (size_t i = 0; i < s.size(); ++i) {
      for (size_t j = i + 1; j < s.size(); ++j) {
        EXPECT_GE(gap(s[i], s[j]), -kTol) << fragment_template(kind).name << " " << i << "," << j;
      }
    }
  }
  // McDowell & de Bono: the pair overlaps by 2 r - 2 (1 - r), r = 2^(-1/3) = 0.793701 (1.174802).
  const auto& m = fragment_template(TemplateKind::kMcDowellDeBono2).spheres;
  ASSERT_EQ(m.size(), 2u);
  EXPECT_NEAR(-gap(m[0], m[1]), 2 * 0.7937005259840998 - 2 * (1 - 0.7937005259840998), 1e-12);
}

TEST(FragmentTemplates, HybridHas17SpheresPerHalfOfThreeSizes) {
  const FragmentTemplate& t = fragment_template(TemplateKind::kHybrid17);
  ASSERT_EQ(t.spheres.size(), 34u);
  EXPECT_TRUE(t.bonded);
  EXPECT_EQ(t.fragments, 2);
  int per_half[2] = {0, 0};
  std::set<double> radii;
  for (const TemplateSphere& s : t.spheres) {
    ASSERT_TRUE(s.fragment == 0 || s.fragment == 1);
    ++per_half[s.fragment];
    bool known = false;
    for (const double r : radii) known = known || std::abs(r - s.radius) < 1e-12;
    if (!known) radii.insert(s.radius);
  }
  EXPECT_EQ(per_half[0], 17);
  EXPECT_EQ(per_half[1], 17);
  ASSERT_EQ(radii.size(), 3u);
  // Per half: the largest radius once (central), the other two 8 times each, all 16 tangent to
  // the mother.
  const double largest = *radii.rbegin();
  for (int f = 0; f < 2; ++f) {
    int central = 0, small = 0;
    std::vector<int> count_of_radius(3, 0);
    for (const TemplateSphere& s : t.spheres) {
      if (s.fragment != f) continue;
      if (std::abs(s.radius - largest) < 1e-12) {
        ++central;
        continue;
      }
      ++small;
      EXPECT_NEAR(mother_gap(s), 0, kTol);
      int idx = 0;
      for (const double r : radii) {
        if (std::abs(r - s.radius) < 1e-12) ++count_of_radius[idx];
        ++idx;
      }
    }
    EXPECT_EQ(central, 1);
    EXPECT_EQ(small, 16);
    EXPECT_EQ(count_of_radius[0], 8);
    EXPECT_EQ(count_of_radius[1], 8);
  }
}

TEST(FragmentTemplates, HybridNoSphereCrossesTheBreakagePlane) {
  const FragmentTemplate& t = fragment_template(TemplateKind::kHybrid17);
  for (const TemplateSphere& s : t.spheres) {
    if (s.fragment == 0) {
      EXPECT_GE(s.centre.z() - s.radius, -kTol);
    } else {
      EXPECT_LE(s.centre.z() + s.radius, kTol);
    }
  }
  // Half 1 is the mirror of half 0, same sphere order.
  for (int i = 0; i < 17; ++i) {
    const TemplateSphere& a = t.spheres[i];
    const TemplateSphere& b = t.spheres[i + 17];
    EXPECT_EQ(a.fragment, 0);
    EXPECT_EQ(b.fragment, 1);
    EXPECT_NEAR((b.centre - Vec3(a.centre.x(), a.centre.y(), -a.centre.z())).norm(), 0, 1e-15);
    EXPECT_EQ(a.radius, b.radius);
  }
}

TEST(FragmentTemplates, HybridDesignTangencies) {
  // The designed contacts, from distances: central sphere r = 1/2 tangent to the plane and the
  // mother; each ring-1 sphere (r = 1/4) touches the plane, the mother and the central sphere;
  // each ring-2 sphere touches the mother, the central sphere and exactly two ring-1 spheres.
  const auto& s = fragment_template(TemplateKind::kHybrid17).spheres;
  int central = -1;
  for (int i = 0; i < 17; ++i) {
    if (std::abs(s[i].radius - 0.5) < 1e-15) central = i;
  }
  ASSERT_GE(central, 0);
  EXPECT_NEAR(s[central].centre.z() - 0.5, 0, 1e-15);
  EXPECT_NEAR(mother_gap(s[central]), 0, kTol);
  for (int i = 0; i < 17; ++i) {
    if (i == central) continue;
    EXPECT_NEAR(gap(s[i], s[central]), 0, kTol) << i;
    if (std::abs(s[i].radius - 0.25) < 1e-15) {
      EXPECT_NEAR(s[i].centre.z() - s[i].radius, 0, kTol) << i;  // on the plane
    } else {
      int ring1_touched = 0;
      for (int j = 0; j < 17; ++j) {
        if (std::abs(s[j].radius - 0.25) < 1e-15 && std::abs(gap(s[i], s[j])) < kTol) {
          ++ring1_touched;
        }
      }
      EXPECT_EQ(ring1_touched, 2) << i;
    }
  }
}

TEST(FragmentTemplates, HybridBondsJoinEveryTouchingPairOfOneHalf) {
  const FragmentTemplate& t = fragment_template(TemplateKind::kHybrid17);
  const auto& s = t.spheres;
  std::set<std::pair<int, int>> bonds;
  for (const auto& [i, j] : t.bonds) {
    ASSERT_TRUE(i >= 0 && j >= 0 && i < 34 && j < 34);
    EXPECT_EQ(s[i].fragment, s[j].fragment) << i << "," << j;
    EXPECT_NEAR(gap(s[i], s[j]), 0, kTol) << i << "," << j;
    bonds.insert({std::min(i, j), std::max(i, j)});
  }
  EXPECT_EQ(bonds.size(), t.bonds.size());  // no duplicates
  // Hand count per half: 8 central-ring1 + 8 central-ring2 + 16 ring2-ring1 = 32.
  EXPECT_EQ(t.bonds.size(), 64u);
  // Completeness: every touching same-half pair is bonded.
  for (int i = 0; i < 34; ++i) {
    for (int j = i + 1; j < 34; ++j) {
      if (s[i].fragment == s[j].fragment && std::abs(gap(s[i], s[j])) < kTol) {
        EXPECT_TRUE(bonds.count({i, j})) << i << "," << j;
      }
    }
  }
  // Each half's bond graph is connected (breadth-first search from its first sphere).
  for (int f = 0; f < 2; ++f) {
    std::vector<bool> seen(34, false);
    std::queue<int> open;
    const int start = f * 17;
    seen[start] = true;
    open.push(start);
    while (!open.empty()) {
      const int i = open.front();
      open.pop();
      for (const auto& [a, b] : t.bonds) {
        const int other = a == i ? b : (b == i ? a : -1);
        if (other >= 0 && !seen[other]) {
          seen[other] = true;
          open.push(other);
        }
      }
    }
    for (int i = 0; i < 34; ++i) {
      if (s[i].fragment == f) {
        EXPECT_TRUE(seen[i]) << "half " << f << " sphere " << i;
      }
    }
  }
}

TEST(FragmentTemplates, UnbondedTemplatesCountOneBodyPerSphere) {
  for (const TemplateKind kind :
       {TemplateKind::kMcDowellDeBono2, TemplateKind::kLoboGuerrero8, TemplateKind::kCiantia14}) {
    const FragmentTemplate& t = fragment_template(kind);
    EXPECT_FALSE(t.bonded) << t.name;
    EXPECT_TRUE(t.bonds.empty()) << t.name;
    EXPECT_EQ(t.fragments, static_cast<int>(t.spheres.size())) << t.name;
    for (const TemplateSphere& s : t.spheres) {
      // Half label: z sign, ties on the plane by x, then y.
      const double key = s.centre.z() != 0   ? s.centre.z()
                         : s.centre.x() != 0 ? s.centre.x()
                                             : s.centre.y();
      EXPECT_EQ(s.fragment, key > 0 ? 0 : 1) << t.name;
    }
  }
  EXPECT_EQ(fragment_template(TemplateKind::kMcDowellDeBono2).fragments, 2);
  EXPECT_EQ(fragment_template(TemplateKind::kLoboGuerrero8).fragments, 8);
  EXPECT_EQ(fragment_template(TemplateKind::kCiantia14).fragments, 14);
}

TEST(FragmentTemplates, McDowellDeBonoTwoEqualSpheresOnTheNormal) {
  const auto& s = fragment_template(TemplateKind::kMcDowellDeBono2).spheres;
  ASSERT_EQ(s.size(), 2u);
  for (const TemplateSphere& x : s) {
    EXPECT_NEAR(x.radius, 0.7937005259840998, 1e-15);  // 2^(-1/3)
    EXPECT_NEAR(x.centre.x(), 0, 1e-15);
    EXPECT_NEAR(x.centre.y(), 0, 1e-15);
    EXPECT_NEAR(mother_gap(x), 0, kTol);
  }
  EXPECT_GT(s[0].centre.z(), 0);
  EXPECT_EQ(s[0].fragment, 0);
  EXPECT_LT(s[1].centre.z(), 0);
  EXPECT_EQ(s[1].fragment, 1);
}

TEST(FragmentTemplates, LoboGuerreroDescartesTangencies) {
  const auto& s = fragment_template(TemplateKind::kLoboGuerrero8).spheres;
  ASSERT_EQ(s.size(), 8u);
  int n_half = 0, n_third = 0, n_sixth = 0;
  for (int i = 0; i < 8; ++i) {
    EXPECT_NEAR(s[i].centre.y(), 0, 1e-15);  // all centres in the x-z plane
    EXPECT_NEAR(mother_gap(s[i]), 0, kTol);  // every disc touches the mother (Descartes chain)
    const int touching = count_touching(s, i);
    if (std::abs(s[i].radius - 0.5) < 1e-15) {
      ++n_half;
      // The two largest lie on the normal, perpendicular to the max-force direction x.
      EXPECT_NEAR(s[i].centre.x(), 0, 1e-15);
      EXPECT_NEAR(std::abs(s[i].centre.z()), 0.5, 1e-15);
      EXPECT_EQ(touching, 5);  // the other large one, both R/3, two R/6
    } else if (std::abs(s[i].radius - 1.0 / 3) < 1e-15) {
      ++n_third;
      EXPECT_NEAR(s[i].centre.z(), 0, 1e-15);
      EXPECT_EQ(touching, 4);  // both large, two R/6
    } else if (std::abs(s[i].radius - 1.0 / 6) < 1e-15) {
      ++n_sixth;
      EXPECT_EQ(touching, 2);  // one large, one R/3
    }
  }
  EXPECT_EQ(n_half, 2);
  EXPECT_EQ(n_third, 2);
  EXPECT_EQ(n_sixth, 4);
  // Descartes' theorem, curvatures k = -1 (mother), 2, 3: k4 = 4 + 2 sqrt(-2 - 3 + 6) = 6.
  EXPECT_NEAR(-1 + 2 + 3 + 2 * std::sqrt(-1 * 2 - 1 * 3 + 2 * 3), 6, 1e-15);
}

TEST(FragmentTemplates, CiantiaApollonianTangencies) {
  const auto& s = fragment_template(TemplateKind::kCiantia14).spheres;
  ASSERT_EQ(s.size(), 14u);
  const double r1 = 1 / (1 + std::sqrt(2.0));
  int n_large = 0, n_small = 0;
  for (int i = 0; i < 14; ++i) {
    EXPECT_NEAR(mother_gap(s[i]), 0, kTol) << i;
    int large_touched = 0;
    for (int j = 0; j < 14; ++j) {
      if (j != i && std::abs(s[j].radius - r1) < 1e-15 && std::abs(gap(s[i], s[j])) < kTol) {
        ++large_touched;
      }
    }
    if (std::abs(s[i].radius - r1) < 1e-15) {
      ++n_large;
      // On an axis: two coordinates zero.
      int zeros = 0;
      for (int a = 0; a < 3; ++a) zeros += std::abs(s[i].centre[a]) < 1e-15;
      EXPECT_EQ(zeros, 2) << i;
      EXPECT_EQ(large_touched, 4) << i;  // the 4 neighbours on the other two axes
    } else {
      ++n_small;
      EXPECT_NEAR(s[i].radius, 0.230093, 1e-6) << i;
      for (int a = 0; a < 3; ++a) {
        EXPECT_NEAR(std::abs(s[i].centre[a]), 0.444506, 1e-6) << i;  // on a cube diagonal
      }
      EXPECT_EQ(large_touched, 3) << i;
    }
  }
  EXPECT_EQ(n_large, 6);
  EXPECT_EQ(n_small, 8);
  // A large sphere lies on the max-force direction (local +x).
  bool on_x = false;
  for (const TemplateSphere& x : s) {
    on_x = on_x || (x.centre - Vec3(1 - r1, 0, 0)).norm() < 1e-15;
  }
  EXPECT_TRUE(on_x);
}

TEST(FragmentTemplates, PlaceTemplateIsARigidMotionTimesRadius) {
  std::mt19937_64 rng(7);
  std::normal_distribution<double> g(0, 1);
  const Vec3 c(0.3, -1.2, 2.5);
  const double radius = 1.7e-3;
  for (int trial = 0; trial < 5; ++trial) {
    const Vec3 n(g(rng), g(rng), g(rng));
    const Vec3 axis(g(rng), g(rng), g(rng));
    const Vec3 ez = n.normalized();
    const Vec3 ex = (axis - axis.dot(ez) * ez).normalized();
    const Vec3 ey = ez.cross(ex);
    for (const TemplateKind kind : kAllKinds) {
      const FragmentTemplate& t = fragment_template(kind);
      const auto placed = place_template(t, c, radius, n, axis);
      ASSERT_EQ(placed.size(), t.spheres.size());
      for (size_t i = 0; i < placed.size(); ++i) {
        EXPECT_NEAR(placed[i].radius, radius * t.spheres[i].radius, 1e-18);
        EXPECT_EQ(placed[i].fragment, t.spheres[i].fragment);
        // Local coordinates recovered by projecting on the expected frame.
        const Vec3 d = (placed[i].centre - c) / radius;
        EXPECT_NEAR(d.dot(ex), t.spheres[i].centre.x(), 1e-12);
        EXPECT_NEAR(d.dot(ey), t.spheres[i].centre.y(), 1e-12);
        EXPECT_NEAR(d.dot(ez), t.spheres[i].centre.z(), 1e-12);
        for (size_t j = i + 1; j < placed.size(); ++j) {
          const double local = (t.spheres[i].centre - t.spheres[j].centre).norm();
          const double world = (placed[i].centre - placed[j].centre).norm();
          EXPECT_NEAR(world, radius * local, 1e-15);
        }
      }
    }
  }
}

TEST(FragmentTemplates, PlaceTemplateMapsLocalAxes) {
  // Normal along world +y, axis (3, 4, 0) whose in-plane part is along +x: local z -> +y,
  // local x -> +x, and (right-handed) local y -> z' x x' = y x x = -z.
  const FragmentTemplate& t = fragment_template(TemplateKind::kMcDowellDeBono2);
  const auto placed = place_template(t, Vec3(1, 2, 3), 2.0, Vec3(0, 5, 0), Vec3(3, 4, 0));
  const double off = 2.0 * (1 - std::cbrt(0.5));
  EXPECT_NEAR((placed[0].centre - Vec3(1, 2 + off, 3)).norm(), 0, 1e-14);  // half 0 on +normal
  EXPECT_NEAR((placed[1].centre - Vec3(1, 2 - off, 3)).norm(), 0, 1e-14);
  // A custom template checks the in-plane directions.
  FragmentTemplate probe;
  probe.spheres = {{Vec3(1, 0, 0), 0.1, 0}, {Vec3(0, 1, 0), 0.1, 0}};
  const auto p = place_template(probe, Vec3::Zero(), 1.0, Vec3(0, 5, 0), Vec3(3, 4, 0));
  EXPECT_NEAR((p[0].centre - Vec3(1, 0, 0)).norm(), 0, 1e-15);
  EXPECT_NEAR((p[1].centre - Vec3(0, 0, -1)).norm(), 0, 1e-15);
}

TEST(FragmentTemplates, PlaceTemplateRejectsDegenerateInput) {
  const FragmentTemplate& t = fragment_template(TemplateKind::kHybrid17);
  const Vec3 c = Vec3::Zero();
  EXPECT_THROW(place_template(t, c, 1, Vec3(0, 0, 1), Vec3(0, 0, 2)), std::invalid_argument);
  EXPECT_THROW(place_template(t, c, 1, Vec3(0, 0, 1), Vec3(0, 0, -3)), std::invalid_argument);
  EXPECT_THROW(place_template(t, c, 1, Vec3(0, 0, 1), Vec3::Zero()), std::invalid_argument);
  EXPECT_THROW(place_template(t, c, 1, Vec3::Zero(), Vec3(1, 0, 0)), std::invalid_argument);
  EXPECT_THROW(place_template(t, c, 0, Vec3(0, 0, 1), Vec3(1, 0, 0)), std::invalid_argument);
  EXPECT_THROW(place_template(t, c, -1, Vec3(0, 0, 1), Vec3(1, 0, 0)), std::invalid_argument);
  EXPECT_THROW(place_template(t, Vec3(std::numeric_limits<double>::quiet_NaN(), 0, 0), 1,
                              Vec3(0, 0, 1), Vec3(1, 0, 0)),
               std::invalid_argument);
  EXPECT_NO_THROW(place_template(t, c, 1, Vec3(0, 0, 1), Vec3(1e-3, 0, 1)));
}

TEST(FragmentTemplates, NamesRoundTrip) {
  for (const TemplateKind kind : kAllKinds) {
    const std::string name = template_kind_name(kind);
    ASSERT_TRUE(parse_template_kind(name).has_value()) << name;
    EXPECT_EQ(*parse_template_kind(name), kind);
    EXPECT_EQ(fragment_template(kind).name, name);
  }
  EXPECT_EQ(template_kind_name(TemplateKind::kHybrid17), "hybrid17");
  EXPECT_EQ(template_kind_name(TemplateKind::kMcDowellDeBono2), "mcdowell_de_bono");
  EXPECT_EQ(template_kind_name(TemplateKind::kLoboGuerrero8), "lobo_guerrero");
  EXPECT_EQ(template_kind_name(TemplateKind::kCiantia14), "ciantia14");
  EXPECT_FALSE(parse_template_kind("Hybrid17").has_value());
  EXPECT_FALSE(parse_template_kind("").has_value());
  // Built once: the same object on every call.
  EXPECT_EQ(&fragment_template(TemplateKind::kCiantia14),
            &fragment_template(TemplateKind::kCiantia14));
}

}  // namespace
}  // namespace fragdem::breakage
