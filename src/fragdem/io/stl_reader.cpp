// STL triangle vertices (the format of point_cloud_reader.hpp).  Binary: 80-byte header, uint32
// count n, then n records of 12 little-endian float32 (normal, three vertices) and a uint16.
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>

#include "fragdem/io/point_cloud_parse.hpp"
#include "fragdem/io/point_cloud_reader.hpp"

namespace fragdem::io {
namespace {

constexpr std::size_t kBinaryPrefixBytes = 84;  // 80 header bytes + uint32 count
constexpr std::size_t kRecord = 50;             // 12 float32 + uint16 attribute

std::uint32_t le_u32(const char* p) {
  unsigned char b[4];
  std::memcpy(b, p, 4);
  return static_cast<std::uint32_t>(b[0]) | (static_cast<std::uint32_t>(b[1]) << 8) |
         (static_cast<std::uint32_t>(b[2]) << 16) | (static_cast<std::uint32_t>(b[3]) << 24);
}

float le_f32(const char* p) { return std::bit_cast<float>(le_u32(p)); }

std::vector<Vec3> read_binary(const std::string& path, const std::string& bytes) {
  const std::size_t n = le_u32(bytes.data() + 80);
  if (bytes.size() != kBinaryPrefixBytes + kRecord * n) {
    cloud::fail(path, 1,
                "binary STL with " + std::to_string(n) + " triangles should have " +
                    std::to_string(kBinaryPrefixBytes + kRecord * n) + " bytes, the file has " +
                    std::to_string(bytes.size()));
  }
  std::vector<Vec3> points;
  points.reserve(3 * n);
  for (std::size_t t = 0; t < n; ++t) {
    const char* r = bytes.data() + kBinaryPrefixBytes + kRecord * t + 12;  // skip the normal
    for (int v = 0; v < 3; ++v) {
      const Vec3 p(le_f32(r + 12 * v), le_f32(r + 12 * v + 4), le_f32(r + 12 * v + 8));
      if (!p.allFinite()) {
        cloud::fail(path, 1,
                    "triangle " + std::to_string(t + 1) + " (byte " +
                        std::to_string(kBinaryPrefixBytes + kRecord * t) +
                        ") has a non-finite vertex");
      }
      points.push_back(p);
    }
  }
  return points;
}

std::vector<Vec3> read_ascii(const std::string& path, const std::string& text) {
  std::vector<Vec3> points;
  cloud::for_each_line(text, [&](int n, std::string_view line) {
    const auto t = cloud::tokens(line);
    if (t.empty() || t[0] != "vertex") return true;
    Vec3 p;
    for (int k = 0; k < 3; ++k) {
      if (t.size() != 4 || !cloud::parse_double(t[static_cast<std::size_t>(k) + 1], p[k]) ||
          !std::isfinite(p[k]))
        cloud::fail(path, n,
                    "expected \"vertex x y z\" with three finite numbers, got \"" +
                        std::string(line) + "\"");
    }
    points.push_back(p);
    return true;
  });
  if (points.empty())
    cloud::fail(path, 0, "no \"vertex x y z\" lines (expected a triangulated STL)");
  if (points.size() % 3 != 0)
    cloud::fail(path, 0, std::to_string(points.size()) + " vertices is not 3 per facet");
  return points;
}

}  // namespace

std::vector<Vec3> read_stl(const std::string& path) {
  const std::string bytes = cloud::read_bytes(path);
  const bool sized_binary =
      bytes.size() >= kBinaryPrefixBytes &&
      bytes.size() == kBinaryPrefixBytes + kRecord * le_u32(bytes.data() + 80);
  const bool starts_solid = bytes.compare(0, 5, "solid") == 0;
  if (sized_binary || !starts_solid) {
    if (bytes.size() < kBinaryPrefixBytes)
      cloud::fail(path, 1,
                  "too short for a binary STL (" + std::to_string(bytes.size()) +
                      " bytes, expected at least 84) and does not start with \"solid\"");
    return read_binary(path, bytes);
  }
  return read_ascii(path, bytes);
}

}  // namespace fragdem::io
