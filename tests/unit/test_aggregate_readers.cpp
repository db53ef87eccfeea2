// Point-cloud readers: one shape written by the test as .xyz, ASCII and binary PLY, ASCII and
// binary STL gives the same template; malformed files give errors naming file and line.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "fragdem/core/error.hpp"
#include "fragdem/genesis/synthetic_aggregates.hpp"
#include "fragdem/io/aggregate_library.hpp"
#include "fragdem/io/point_cloud_reader.hpp"

namespace fs = std::filesystem;
using fragdem::ScenarioError;
using fragdem::Vec3;
using fragdem::genesis::AggregateTemplate;

namespace {

fs::path scratch_dir() {
  const auto* info = testing::UnitTest::GetInstance()->current_test_info();
  const fs::path d = fs::temp_directory_path() /
                     ("fragdem_" + std::string(info->test_suite_name()) + "_" + info->name());
  fs::create_directories(d);
  return d;
}

void write(const fs::path& p, const std::string& bytes) {
  std::ofstream(p, std::ios::binary) << bytes;
}

template <class T>
void put(std::string& s, T v, bool big = false) {
  char b[sizeof(T)];
  std::memcpy(b, &v, sizeof(T));
  if (big) std::reverse(b, b + sizeof(T));
  s.append(b, sizeof(T));
}

struct Mesh {
  std::vector<Vec3> v;
  std::vector<std::array<std::uint32_t, 3>> f;
};

Mesh shape() {
  const auto s = fragdem::genesis::synthetic_aggregates(1, 3).front().shape;
  Mesh m{s.vertices, s.triangles};
  for (Vec3& p : m.v) p = p * 12.5 + Vec3(100, -50, 3);  // [mm], off the origin
  return m;
}

std::string ply_header(const Mesh& m, const std::string& format, const std::string& type) {
  return "ply\nformat " + format + " 1.0\ncomment written by the test\nelement vertex " +
         std::to_string(m.v.size()) + "\nproperty " + type + " x\nproperty " + type +
         " y\nproperty uchar red\nproperty " + type + " z\nelement face " +
         std::to_string(m.f.size()) + "\nproperty list uchar int vertex_indices\nend_header\n";
}

std::string ply_binary(const Mesh& m, bool big, bool doubles) {
  std::string s = ply_header(m, big ? "binary_big_endian" : "binary_little_endian",
                             doubles ? "double" : "float");
  for (const Vec3& p : m.v) {
    for (int k : {0, 1, -1, 2}) {
      if (k < 0)
        put<std::uint8_t>(s, 200);
      else if (doubles)
        put<double>(s, p[k], big);
      else
        put<float>(s, static_cast<float>(p[k]), big);
    }
  }
  for (const auto& t : m.f) {
    put<std::uint8_t>(s, 3);
    for (auto i : t) put<std::int32_t>(s, static_cast<std::int32_t>(i), big);
  }
  return s;
}

std::string stl_binary(const Mesh& m) {
  std::string s(80, ' ');
  s.replace(0, 11, "solid fake!");  // binary files may start with "solid"
  put<std::uint32_t>(s, static_cast<std::uint32_t>(m.f.size()));
  for (const auto& t : m.f) {
    for (int k = 0; k < 3; ++k) put<float>(s, 0.f);
    for (auto i : t)
      for (int k = 0; k < 3; ++k) put<float>(s, static_cast<float>(m.v[i][k]));
    put<std::uint16_t>(s, 0);
  }
  return s;
}

std::string error_of(const fs::path& p) {
  try {
    fragdem::io::load_aggregate_template(p.string());
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace

TEST(AggregateReaders, AllFormatsGiveTheSameTemplate) {
  const Mesh m = shape();
  const fs::path d = scratch_dir();
  std::string xyz = "# x y z [mm]\n\n", ascii = ply_header(m, "ascii", "float"),
              stl = "solid test\n";
  for (const Vec3& p : m.v) {
    xyz += fmt::format("{:.17g} {:.17g}\t{:.17g} 0 0 1\n", p.x(), p.y(), p.z());
    ascii += fmt::format("{:.17g} {:.17g} 7 {:.17g}\n", p.x(), p.y(), p.z());
  }
  for (const auto& t : m.f) {
    ascii += fmt::format("3 {} {} {}\n", t[0], t[1], t[2]);
    stl += " facet normal 0 0 0\n  outer loop\n";
    for (auto i : t)
      stl += fmt::format("   vertex {:.9g} {:.9g} {:.9g}\n", m.v[i].x(), m.v[i].y(), m.v[i].z());
    stl += "  endloop\n endfacet\n";
  }
  stl += "endsolid test\n";
  write(d / "a.xyz", xyz);
  write(d / "b.ply", ascii);
  write(d / "c.ply", ply_binary(m, false, false));
  write(d / "d.PLY", ply_binary(m, true, true));
  write(d / "e.stl", stl);
  write(d / "f.stl", stl_binary(m));
  const auto all = fragdem::io::load_aggregate_templates(d.string());
  ASSERT_EQ(all.size(), 6u);
  const AggregateTemplate& ref = all[0];
  EXPECT_EQ(ref.name, "a");
  EXPECT_EQ(fragdem::io::read_point_cloud((d / "e.stl").string()).size(), 3 * m.f.size());
  for (const AggregateTemplate& t : all) {
    SCOPED_TRACE(t.name);
    // Vertex counts are not compared: points on a flat fracture face sit a rounding error off its
    // plane, so which of them are hull vertices depends on the digits written.
    EXPECT_NEAR(t.source_sieve_size, ref.source_sieve_size, 1e-5 * ref.source_sieve_size);
    EXPECT_NEAR(t.volume, ref.volume, 1e-5 * ref.volume);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(t.box_extents[k], ref.box_extents[k], 1e-5);
  }
}

TEST(AggregateReaders, BadFilesNameFileAndLine) {
  const fs::path d = scratch_dir();
  const auto expect = [&](const std::string& name, const std::string& content,
                          const std::string& where, const std::string& what) {
    write(d / name, content);
    const std::string e = error_of(d / name);
    EXPECT_NE(e.find((d / name).string() + ":" + where), std::string::npos) << e;
    EXPECT_NE(e.find(what), std::string::npos) << e;
  };
  expect("bad.xyz", "0 0 0\n1 0 0\n1 x 0\n", "3:", "expected three finite numbers");
  expect("three.xyz", "0 0 0\n1 0 0\n0 1 0\n", "0:", "at least 4 points");
  expect("flat.xyz", "0 0 0\n1 0 0\n0 1 0\n1 1 0\n0.5 0.2 0\n", "0:", "no volume");
  expect("magic.ply", "plx\n", "1:", "expected \"ply\"");
  expect("format.ply", "ply\nformat ascii 2.0\n", "2:", "format <encoding> 1.0");
  expect("enc.ply", "ply\nformat binary_middle_endian 1.0\nend_header\n", "2:", "unknown format");
  expect("type.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty quad x\nend_header\n",
         "4:", "unknown property type");
  expect(
      "noz.ply",
      "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\nend_header\n",
      "3:", "property float or double \"z\"");
  expect("short.ply",
         "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty "
         "float z\nend_header\n"
         "0 0 0\n1 0 0\n0 1\n",
         "10:", "expected 3 values for vertex 3");
  expect("trunc.ply",
         "ply\nformat ascii 1.0\nelement vertex 5\nproperty float x\nproperty float y\nproperty "
         "float z\nend_header\n"
         "0 0 0\n1 0 0\n0 1 0\n0 0 1\n",
         "11:", "data end inside vertex 5 of 5");
  expect("nohead.ply", "ply\nformat ascii 1.0\nelement vertex 4\n", "0:", "no \"end_header\"");
  std::string bin =
      "ply\nformat binary_little_endian 1.0\nelement vertex 4\nproperty double x\nproperty double "
      "y\n"
      "property double z\nend_header\n";
  put<double>(bin, 1.0);
  expect("bin.ply", bin, "7:", "inside vertex 1 of 4");
  std::string stl(80, ' ');
  put<std::uint32_t>(stl, 2);
  stl += std::string(60, '\0');
  expect("trunc.stl", stl, "1:", "should have 184 bytes, the file has 144");
  expect("ascii.stl", "solid s\nfacet normal 0 0 1\nouter loop\nvertex 0 0\n",
         "4:", "expected \"vertex x y z\"");
  expect("shape.obj", "v 0 0 0\n", "0:", "unknown extension");
  EXPECT_NE(error_of(d / "missing.xyz").find("cannot open"), std::string::npos);
}
