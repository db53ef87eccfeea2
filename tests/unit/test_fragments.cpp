#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <queue>
#include <random>
#include <stdexcept>
#include <vector>

#include "fragdem/measure/fragments.hpp"
#include "support/units.hpp"

namespace fragdem::measure {
namespace {

using test_support::kMm;

double ball_volume(double r) { return 4.0 / 3.0 * std::numbers::pi * r * r * r; }

void expect_vec_near(const Vec3& got, const Vec3& want, double tol) {
  EXPECT_NEAR(got.x(), want.x(), tol);
  EXPECT_NEAR(got.y(), want.y(), tol);
  EXPECT_NEAR(got.z(), want.z(), tol);
}

// Chain 0-1-2, pair 3-4, lone ball 5; masses chosen so the mass order differs from slot order.
struct ChainCase {
  std::vector<Vec3> x{Vec3(0, 0, 0) * kMm, Vec3(1, 0, 0) * kMm, Vec3(2, 0, 0) * kMm,
                      Vec3(5, 1, 0) * kMm, Vec3(6, 1, 0) * kMm, Vec3(9, 0, 2) * kMm};
  std::vector<double> r{0.5 * kMm, 0.5 * kMm, 0.5 * kMm, 0.5 * kMm, 0.5 * kMm, 0.5 * kMm};
  std::vector<double> m{1, 2, 3, 4, 5, 7};
  std::vector<std::uint32_t> a{0, 1, 3};
  std::vector<std::uint32_t> b{1, 2, 4};
};

TEST(Fragments, ChainPairAndLoneBall) {
  const ChainCase c;
  const FragmentSet s = find_fragments(c.x, c.r, c.m, c.a, c.b);
  ASSERT_EQ(s.fragments.size(), 3u);
  EXPECT_DOUBLE_EQ(s.total_mass, 22.0);

  // Largest first: {3,4} 9 kg, {5} 7 kg, {0,1,2} 6 kg.
  const Fragment& pair = s.fragments[0];
  EXPECT_EQ(pair.balls, 2u);
  EXPECT_DOUBLE_EQ(pair.mass, 9.0);
  expect_vec_near(pair.centroid, Vec3(50.0 / 9.0, 1, 0) * kMm, 1e-15);  // (4*5 + 5*6) / 9
  const Fragment& lone = s.fragments[1];
  EXPECT_EQ(lone.balls, 1u);
  EXPECT_DOUBLE_EQ(lone.mass, 7.0);
  expect_vec_near(lone.centroid, Vec3(9, 0, 2) * kMm, 1e-15);
  const Fragment& chain = s.fragments[2];
  EXPECT_EQ(chain.balls, 3u);
  EXPECT_DOUBLE_EQ(chain.mass, 6.0);
  expect_vec_near(chain.centroid, Vec3(4.0 / 3.0, 0, 0) * kMm, 1e-15);  // (0*1 + 1*2 + 2*3) / 6
  EXPECT_NEAR(chain.solid_volume, 3 * ball_volume(0.5 * kMm), 1e-24);

  for (int k = 0; k < 3; ++k) EXPECT_EQ(s.fragments[k].label, k);
  EXPECT_EQ(s.label_of, (std::vector<std::int32_t>{2, 2, 2, 0, 0, 1}));
  EXPECT_DOUBLE_EQ(s.largest_mass_fraction(), 9.0 / 22.0);
}

TEST(Fragments, SingleBallEquivalentDiameter) {
  const std::vector<Vec3> x{Vec3(1, 2, 3)};
  const std::vector<double> r{0.3 * kMm};
  const std::vector<double> m{2e-7};
  const FragmentSet solid = find_fragments(x, r, m, {}, {});
  ASSERT_EQ(solid.fragments.size(), 1u);
  EXPECT_NEAR(solid.fragments[0].equivalent_diameter, 0.6 * kMm, 1e-18);
  // With phi = 0.74 the bulk sphere holds V / phi: its diameter grows by phi^(-1/3).
  const FragmentSet bulk = find_fragments(x, r, m, {}, {}, 0.74);
  EXPECT_NEAR(bulk.fragments[0].equivalent_diameter, 0.6 * kMm / std::cbrt(0.74), 1e-18);
  EXPECT_DOUBLE_EQ(bulk.largest_mass_fraction(), 1.0);
}

TEST(Fragments, EqualMassesOrderedBySmallestSlot) {
  // {0} 1, {1} 1, {2} 2, {3,4} 2 -> labels {2}=0, {3,4}=1, {0}=2, {1}=3.
  const std::vector<Vec3> x(5, Vec3::Zero());
  const std::vector<double> r(5, 1e-4);
  const std::vector<double> m{1, 1, 2, 1, 1};
  const std::vector<std::uint32_t> a{4}, b{3};
  const FragmentSet s = find_fragments(x, r, m, a, b);
  EXPECT_EQ(s.label_of, (std::vector<std::int32_t>{2, 3, 0, 1, 1}));
  EXPECT_EQ(s.fragments[1].balls, 2u);
}

TEST(Fragments, NoBondsGiveOneFragmentPerBall) {
  const std::size_t n = 7;
  std::vector<Vec3> x;
  std::vector<double> r, m;
  for (std::size_t i = 0; i < n; ++i) {
    x.emplace_back(static_cast<double>(i), 0, 0);
    r.push_back(1e-4);
    m.push_back(1.0 + static_cast<double>(i));  // heavier slots come first
  }
  const FragmentSet s = find_fragments(x, r, m, {}, {});
  ASSERT_EQ(s.fragments.size(), n);
  for (std::size_t i = 0; i < n; ++i) {
    EXPECT_EQ(s.label_of[i], static_cast<std::int32_t>(n - 1 - i));
    EXPECT_EQ(s.fragments[i].balls, 1u);
  }
}

TEST(Fragments, IncludeMaskExcludesBallsAndTheirBonds) {
  const ChainCase c;
  // Drop the middle ball of the chain and the lone ball: 0 and 2 fall apart.
  const std::vector<std::uint8_t> include{1, 0, 1, 1, 1, 0};
  const FragmentSet s = find_fragments(c.x, c.r, c.m, c.a, c.b, 1.0, include);
  ASSERT_EQ(s.fragments.size(), 3u);
  EXPECT_DOUBLE_EQ(s.total_mass, 1 + 3 + 4 + 5);
  EXPECT_EQ(s.label_of, (std::vector<std::int32_t>{2, -1, 1, 0, 0, -1}));
  EXPECT_DOUBLE_EQ(s.fragments[0].mass, 9.0);
  EXPECT_DOUBLE_EQ(s.fragments[1].mass, 3.0);
  EXPECT_DOUBLE_EQ(s.fragments[2].mass, 1.0);
}

TEST(Fragments, RandomGraphMatchesBreadthFirstSearch) {
  std::mt19937_64 g(12345);
  const std::uint32_t n = 600;
  std::uniform_int_distribution<std::uint32_t> slot(0, n - 1);
  std::uniform_real_distribution<double> unit(0.5, 1.5);
  std::vector<Vec3> x(n);
  std::vector<double> r(n), m(n);
  for (std::uint32_t i = 0; i < n; ++i) {
    x[i] = Vec3(unit(g), unit(g), unit(g));
    r[i] = 1e-4 * unit(g);
    m[i] = unit(g);
  }
  std::vector<std::uint32_t> a, b;
  std::vector<std::vector<std::uint32_t>> adjacent(n);
  for (int k = 0; k < 500; ++k) {  // below the percolation threshold: many components
    a.push_back(slot(g));
    b.push_back(slot(g));
    adjacent[a.back()].push_back(b.back());
    adjacent[b.back()].push_back(a.back());
  }
  // Independent components by BFS.
  std::vector<int> component(n, -1);
  std::vector<double> component_mass;
  for (std::uint32_t start = 0; start < n; ++start) {
    if (component[start] >= 0) continue;
    const int id = static_cast<int>(component_mass.size());
    component_mass.push_back(0);
    std::queue<std::uint32_t> open;
    open.push(start);
    component[start] = id;
    while (!open.empty()) {
      const std::uint32_t i = open.front();
      open.pop();
      component_mass[static_cast<std::size_t>(id)] += m[i];
      for (std::uint32_t j : adjacent[i])
        if (component[j] < 0) {
          component[j] = id;
          open.push(j);
        }
    }
  }
  const FragmentSet s = find_fragments(x, r, m, a, b);
  ASSERT_EQ(s.fragments.size(), component_mass.size());
  ASSERT_GT(s.fragments.size(), 100u);
  // Same partition: the BFS component determines the label and vice versa.
  std::map<int, std::int32_t> label_of_component;
  std::map<std::int32_t, int> component_of_label;
  for (std::uint32_t i = 0; i < n; ++i) {
    const auto [it1, new1] = label_of_component.emplace(component[i], s.label_of[i]);
    const auto [it2, new2] = component_of_label.emplace(s.label_of[i], component[i]);
    EXPECT_EQ(it1->second, s.label_of[i]);
    EXPECT_EQ(it2->second, component[i]);
  }
  for (const auto& [id, label] : label_of_component)
    EXPECT_NEAR(s.fragments[static_cast<std::size_t>(label)].mass,
                component_mass[static_cast<std::size_t>(id)], 1e-12);
  for (std::size_t k = 1; k < s.fragments.size(); ++k)
    EXPECT_GE(s.fragments[k - 1].mass, s.fragments[k].mass);
}

TEST(Fragments, CsvHasHeaderAndOneRowPerFragment) {
  const ChainCase c;
  const std::string csv = fragments_csv(find_fragments(c.x, c.r, c.m, c.a, c.b));
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "label,balls,mass,solid_volume,equivalent_diameter,cx,cy,cz");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 4);
  EXPECT_NE(csv.find("\n1,1,7,"), std::string::npos);  // the lone ball, second by mass
  const std::string first_row = csv.substr(csv.find('\n') + 1);
  EXPECT_EQ(std::count(first_row.begin(), first_row.begin() + first_row.find('\n'), ','), 7);
}

TEST(Fragments, RejectsInconsistentInput) {
  const ChainCase c;
  const std::vector<std::uint32_t> bad{0, 1, 6};
  EXPECT_THROW((void)find_fragments(c.x, c.r, c.m, bad, c.b), std::invalid_argument);
  EXPECT_THROW((void)find_fragments(c.x, c.r, c.m, c.a, c.b, 0.0), std::invalid_argument);
  const std::vector<double> short_mass{1, 2};
  EXPECT_THROW((void)find_fragments(c.x, c.r, short_mass, c.a, c.b), std::invalid_argument);
}

}  // namespace
}  // namespace fragdem::measure
