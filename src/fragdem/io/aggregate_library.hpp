// Aggregate templates from files: each .xyz/.ply/.stl point cloud (point_cloud_reader.hpp) made
// into a genesis::AggregateTemplate (its convex hull, normalised), and the inverse: a template's
// hull written as an ASCII PLY mesh (vertices and triangles), which MeshLab and ParaView open.
#pragma once
#include <string>
#include <vector>

#include "fragdem/genesis/aggregate_template.hpp"

namespace fragdem::io {

// One template, named after the file stem.  Throws ScenarioError at FILE:LINE for unreadable
// or malformed files, too few points or a cloud without volume.
genesis::AggregateTemplate load_aggregate_template(const std::string& path);

// Every .xyz, .ply and .stl file directly in `dir`, in file-name order (so a seed picks the same
// template on every system).  Throws ScenarioError if `dir` holds none, or a file fails.
std::vector<genesis::AggregateTemplate> load_aggregate_templates(const std::string& dir);

// ASCII PLY of `vertices` and `triangles` (indices into vertices), with one "comment" line per
// entry of `comments`.  Throws std::runtime_error if the file cannot be written.
void write_ply_mesh(const std::string& path, const std::vector<Vec3>& vertices,
                    const std::vector<std::array<std::uint32_t, 3>>& triangles,
                    const std::vector<std::string>& comments);

}  // namespace fragdem::io
