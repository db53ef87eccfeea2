// Points of an aggregate shape from a scan or a mesh file (seed sec. 6.3.3: X-ray scans of 20
// aggregates, "characterized by 20,000 to 30,000 points").  Only the points are read; the
// surface is rebuilt from them (genesis/aggregate_template.hpp), so faces are not needed.
//
// Formats, chosen by the file extension (case-insensitive):
//   .xyz  one point per line, "x y z" (spaces, tabs or commas; further columns such as normals
//         or colours are ignored); blank lines and lines starting with '#' are skipped.
//   .ply  Stanford PLY (Turk 1994), format ascii 1.0, binary_little_endian 1.0 or
//         binary_big_endian 1.0; element "vertex" with scalar properties x, y, z of type
//         float/float32 or double/float64; other elements (faces, edges) and properties, lists
//         included, are skipped.
//   .stl  triangulated STL, ASCII ("solid ... facet normal ... vertex x y z ...") or binary
//         (80-byte header, uint32 triangle count, 50 bytes per triangle); a file whose size is
//         exactly 84 + 50 n for its count n is binary even if it starts with "solid".
// Coordinates are returned as read (no unit conversion: only the shape matters).
//
// Errors: fragdem::ScenarioError with one issue at FILE:LINE naming what was expected (for
// binary data the line of "end_header" or 1, and the byte offset in the message).
#pragma once
#include <string>
#include <vector>

#include "fragdem/core/vec3.hpp"

namespace fragdem::io {

std::vector<Vec3> read_point_cloud(const std::string& path);

std::vector<Vec3> read_xyz(const std::string& path);
std::vector<Vec3> read_ply(const std::string& path);
std::vector<Vec3> read_stl(const std::string& path);

}  // namespace fragdem::io
