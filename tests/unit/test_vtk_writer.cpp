// VTK snapshots: well-formed XML, the right counts, every array named, values exact;
// wall meshes; the .pvd series and its resume.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

#include "fragdem/io/vtk_writer.hpp"
#include "support/slurp.hpp"

namespace fs = std::filesystem;
using fragdem::Vec3;
using fragdem::test_support::slurp;
namespace io = fragdem::io;
namespace world = fragdem::world;

namespace {

fs::path temp_dir() {
  const auto* info = testing::UnitTest::GetInstance()->current_test_info();
  const fs::path dir = fs::temp_directory_path() /
                       ("fragdem_" + std::string(info->test_suite_name()) + "_" + info->name());
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// A minimal XML check: tags balance and nest, attributes are quoted, one root element.
// Enough to catch a writer bug; not a validating parser.
bool well_formed(const std::string& xml, std::string& why) {
  std::vector<std::string> open;
  int roots = 0;
  for (std::size_t k = xml.find('<'); k != std::string::npos; k = xml.find('<', k)) {
    if (xml.compare(k, 4, "<!--") == 0) {
      const auto e = xml.find("-->", k + 4);
      if (e == std::string::npos) return why = "unclosed comment", false;
      k = e + 3;
      continue;
    }
    const auto e = xml.find('>', k);
    if (e == std::string::npos) return why = "unclosed tag", false;
    std::string tag = xml.substr(k + 1, e - k - 1);
    k = e + 1;
    if (tag.front() == '?') continue;
    if (std::count(tag.begin(), tag.end(), '"') % 2) return why = "odd quotes: " + tag, false;
    if (tag.front() == '/') {
      if (open.empty() || open.back() != tag.substr(1)) return why = "mismatched </" + tag, false;
      open.pop_back();
      continue;
    }
    const bool self_closing = tag.back() == '/';
    const std::string name = tag.substr(0, tag.find_first_of(" \n/"));
    if (open.empty()) ++roots;
    if (!self_closing) open.push_back(name);
  }
  if (!open.empty()) return why = "unclosed <" + open.back() + ">", false;
  if (roots != 1) return why = "roots: " + std::to_string(roots), false;
  return true;
}

int count(const std::string& s, const std::string& what) {
  int n = 0;
  for (auto k = s.find(what); k != std::string::npos; k = s.find(what, k + 1)) ++n;
  return n;
}

// The whitespace-separated values inside the DataArray named `name`.
std::vector<double> array_values(const std::string& xml, const std::string& name) {
  const auto at = xml.find("Name=\"" + name + "\"");
  if (at == std::string::npos) return {};
  const auto begin = xml.find('>', at) + 1;
  const auto end = xml.find("</DataArray>", begin);
  std::istringstream in(xml.substr(begin, end - begin));
  std::vector<double> v;
  for (std::string t; in >> t;) v.push_back(std::strtod(t.c_str(), nullptr));
  return v;
}

world::ParticleStore three_particles() {
  world::ParticleStore p;
  for (int k = 0; k < 3; ++k) {
    world::ParticleInit init;
    init.radius = 1e-3 * (k + 1) / 3.0;
    init.position = Vec3(0.1 * k, -0.2, 1.0 / 7.0);
    init.velocity = Vec3(k, 0, -1);
    init.material = k % 2;
    init.fixed = k == 2;
    init.density = 2500;
    p.add(init);
  }
  p.f_contact[1] = Vec3(1e-9, 2.5, -3);
  p.cluster[0] = 7;
  return p;
}

}  // namespace

TEST(VtkWriter, ParticlesVtuIsWellFormedWithAllArrays) {
  const fs::path dir = temp_dir();
  const world::ParticleStore p = three_particles();
  const fs::path path = dir / "snapshots" / "particles_0.vtu";
  io::write_particles_vtu(path.string(), p, {"glass", "steel--x"});
  const std::string xml = slurp(path);
  std::string why;
  EXPECT_TRUE(well_formed(xml, why)) << why;
  EXPECT_FALSE(fs::exists(path.string() + ".tmp"));
  EXPECT_NE(xml.find("NumberOfPoints=\"3\""), std::string::npos);
  EXPECT_NE(xml.find("type=\"UnstructuredGrid\""), std::string::npos);
  for (const char* name :
       {"id", "radius", "velocity", "angular_velocity", "force", "material", "cluster",
        "generation", "fixed", "position", "connectivity", "offsets", "types"}) {
    EXPECT_EQ(count(xml, std::string("Name=\"") + name + "\""), 1) << name;
  }
  EXPECT_EQ(count(xml, "<DataArray"), 13);
  // Values read back exactly, in slot order.
  EXPECT_EQ(array_values(xml, "radius"), p.radius);
  const auto x = array_values(xml, "position");
  ASSERT_EQ(x.size(), 9u);
  EXPECT_EQ(x[3], p.x[1].x());
  EXPECT_EQ(x[8], p.x[2].z());
  const auto f = array_values(xml, "force");
  ASSERT_EQ(f.size(), 9u);
  EXPECT_EQ(f[3], 1e-9);
  EXPECT_EQ(array_values(xml, "fixed"), (std::vector<double>{0, 0, 1}));
  EXPECT_EQ(array_values(xml, "cluster"), (std::vector<double>{7, -1, -1}));
  EXPECT_EQ(array_values(xml, "offsets"), (std::vector<double>{1, 2, 3}));
}

TEST(VtkWriter, EmptyParticleSetIsStillValid) {
  const fs::path path = temp_dir() / "empty.vtu";
  io::write_particles_vtu(path.string(), world::ParticleStore{}, {});
  std::string why;
  EXPECT_TRUE(well_formed(slurp(path), why)) << why;
}

TEST(VtkWriter, WallMeshesHaveTheExpectedPolygons) {
  std::vector<world::Wall> walls(3);
  walls[0].name = "floor";
  walls[1].name = "platen";
  walls[1].shape = world::WallShape::kDisk;
  walls[1].point = Vec3(0, 0, 0.01);
  walls[1].normal = Vec3(0, 0, -1);
  walls[1].radius = 0.005;
  walls[1].force = Vec3(0, 0, 42);
  walls[2].name = "cell";
  walls[2].shape = world::WallShape::kCylinder;
  walls[2].normal = Vec3(0, 1, 1).normalized();
  walls[2].radius = 0.005;
  walls[2].height = 0.02;
  const io::WallMesh mesh = io::build_wall_mesh(walls, 0.5);
  EXPECT_EQ(mesh.points.size(), 4u + 48u + 96u);
  EXPECT_EQ(mesh.offsets.size(), 1u + 1u + 48u);
  EXPECT_EQ(mesh.offsets.back(), static_cast<std::int64_t>(mesh.connectivity.size()));
  // Plane corners lie in the plane, at distance h*sqrt(2) from its point.
  for (int k = 0; k < 4; ++k) {
    EXPECT_NEAR(mesh.points[k].z(), 0.0, 1e-15);
    EXPECT_NEAR(mesh.points[k].norm(), 0.5 * std::sqrt(2.0), 1e-12);
  }
  // Cylinder points lie on the mantle: distance to the axis equals the radius.
  for (std::size_t k = 52; k < mesh.points.size(); ++k) {
    const Vec3 d = mesh.points[k] - walls[2].point;
    EXPECT_NEAR((d - d.dot(walls[2].normal) * walls[2].normal).norm(), 0.005, 1e-12);
  }

  const fs::path path = temp_dir() / "walls_0.vtp";
  io::write_walls_vtp(path.string(), walls, 0.5);
  const std::string xml = slurp(path);
  std::string why;
  EXPECT_TRUE(well_formed(xml, why)) << why;
  EXPECT_NE(xml.find("NumberOfPolys=\"50\""), std::string::npos);
  const auto wall = array_values(xml, "wall");
  ASSERT_EQ(wall.size(), 50u);
  EXPECT_EQ(wall[1], 1);
  EXPECT_EQ(wall[49], 2);
  const auto force = array_values(xml, "force");
  ASSERT_EQ(force.size(), 150u);
  EXPECT_EQ(force[5], 42);
}

TEST(VtkWriter, PlanePatchCoversTheParticles) {
  const world::ParticleStore p = three_particles();
  std::vector<world::Wall> walls(1);
  walls[0].point = Vec3(1, 1, 0);
  const double h = io::plane_patch_half_size(p, walls);
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec3 d = p.x[i] - walls[0].point;
    EXPECT_LE(std::abs(d.x()) + p.radius[i], h);
    EXPECT_LE(std::abs(d.y()) + p.radius[i], h);
  }
  EXPECT_EQ(io::plane_patch_half_size(world::ParticleStore{}, walls), 1.0);
}

TEST(PvdSeries, ListsSnapshotsAndResumes) {
  const fs::path dir = temp_dir();
  const std::string pvd = (dir / "snapshots.pvd").string();
  io::PvdSeries series(pvd);
  for (int k = 0; k < 3; ++k) {
    series.add(1e-5 * k, (dir / "snapshots" / ("particles_" + std::to_string(k) + ".vtu")).string(),
               (dir / "snapshots" / ("walls_" + std::to_string(k) + ".vtp")).string());
  }
  const std::string xml = slurp(pvd);
  std::string why;
  EXPECT_TRUE(well_formed(xml, why)) << why;
  EXPECT_EQ(count(xml, "<DataSet"), 6);
  EXPECT_NE(xml.find("file=\"snapshots/particles_1.vtu\""), std::string::npos);
  EXPECT_NE(xml.find("part=\"1\" file=\"snapshots/walls_2.vtp\""), std::string::npos);

  // A resume from t = 1e-5 keeps the first two times and re-adding a time replaces it.
  io::PvdSeries resumed = io::PvdSeries::resume(pvd, 1e-5);
  ASSERT_EQ(resumed.entries().size(), 4u);
  EXPECT_EQ(resumed.entries()[2].time, 1e-5);
  EXPECT_EQ(resumed.entries()[3].file, "snapshots/walls_1.vtp");
  resumed.add(1e-5, (dir / "p.vtu").string());
  EXPECT_EQ(resumed.entries().size(), 3u);
  EXPECT_EQ(resumed.entries().back().file, "p.vtu");
  EXPECT_EQ(io::PvdSeries::resume((dir / "none.pvd").string(), 1.0).entries().size(), 0u);
}
