#include "fragdem/io/crack_vtk.hpp"

#include <fmt/format.h>

#include "fragdem/io/atomic_file.hpp"

namespace fragdem::io {

void write_crack_points_vtk(const std::string& path, const std::vector<world::BondBreak>& breaks) {
  std::string s = "# vtk DataFile Version 3.0\nfragdem broken bonds\nASCII\nDATASET POLYDATA\n";
  const std::size_t n = breaks.size();
  s += fmt::format("POINTS {} double\n", n);
  for (const auto& b : breaks)
    s += fmt::format("{} {} {}\n", b.position.x(), b.position.y(), b.position.z());
  s += fmt::format("VERTICES {} {}\n", n, 2 * n);
  for (std::size_t i = 0; i < n; ++i) s += fmt::format("1 {}\n", i);
  s += fmt::format("POINT_DATA {}\nSCALARS mode int 1\nLOOKUP_TABLE default\n", n);
  for (const auto& b : breaks) s += b.tensile ? "1\n" : "0\n";
  s += "SCALARS type int 1\nLOOKUP_TABLE default\n";
  for (const auto& b : breaks) s += fmt::format("{}\n", b.type);
  s += "SCALARS time double 1\nLOOKUP_TABLE default\n";
  for (const auto& b : breaks) s += fmt::format("{}\n", b.time);
  s += "SCALARS step double 1\nLOOKUP_TABLE default\n";
  for (const auto& b : breaks) s += fmt::format("{}\n", static_cast<double>(b.step));
  write_file_atomic(path, s);
}

}  // namespace fragdem::io
