#include "fragdem/run/aggregate_command.hpp"

#include <fmt/format.h>

#include <array>
#include <filesystem>
#include <iostream>
#include <stdexcept>

#include "fragdem/genesis/synthetic_aggregates.hpp"
#include "fragdem/io/aggregate_library.hpp"
#include "fragdem/io/atomic_file.hpp"

namespace fragdem::run {
namespace {

constexpr const char* kProcedure =
    R"(Synthetic crushed-granite aggregate templates, standing in for the 20 X-ray scanned aggregates
of the seed (sec. 6.3.3), which are not available.  Each file is the convex hull of a point cloud
(vertices in mm, outward triangles); fragdem reads it as a template like a scan (only the points
are used) and scales it to each aggregate's size.

Procedure (genesis/synthetic_aggregates.hpp, all draws from the seed below):
1. Zingg class by position: per ten templates 5 equant, 2 elongated, 2 flat, 1 bladed;
   target ratios EI = b/a and FI = c/b uniform in the class's box (equant EI, FI in [0.70, 0.95];
   elongated EI in [0.45, 0.62], FI in [0.70, 0.92]; flat EI in [0.70, 0.92], FI in [0.40, 0.60];
   bladed EI in [0.48, 0.62], FI in [0.45, 0.60]).
2. 400-700 directions uniform on the sphere, radius 1 + 8 smooth random bumps (amplitude
   +-0.12, width 0.3-0.6 rad) + roughness +-0.01, stretched to semi-axes a = 10 mm, b = EI a,
   c = FI b.
3. 5-10 fracture planes with random normals, each at 70-90 % of the current support distance;
   points beyond a plane are projected onto it (flat faces, sharp edges).
4. Convex hull; the measured ratios (minimum-volume bounding box a >= b >= c) must fall in the
   target class, else the template is drawn again.

Columns: EI, FI measured on the hull's minimum bounding box (Zingg 1935 classes at 2/3);
drawn EI, FI before the cuts; V/b^3 the volume shape factor for the sieve size b; d_eq/b the
equivalent-sphere diameter over b; a/c the elongation-flatness ratio (EN 933-4 counts a/c > 3 as
non-cubical).
)";

}  // namespace

int run_aggregates(const AggregateRequest& request) {
  try {
    if (request.out_dir.empty()) throw std::invalid_argument("--out is required");
    if (request.count < 1 || request.count > 999)
      throw std::invalid_argument("--count must be in 1..999");
    const auto shapes = genesis::synthetic_aggregates(request.count, request.seed);
    std::filesystem::create_directories(request.out_dir);
    std::string md = "# Aggregate templates\n\n" + std::string(kProcedure);
    md += fmt::format("\nMade by `fragdem aggregates --out DIR --count {} --seed {}`.\n\n",
                      request.count, request.seed);
    md +=
        "| file | class | EI | FI | drawn EI | drawn FI | a/c | cuts | points | hull vertices | "
        "facets | V/b^3 | d_eq/b | b [mm] |\n";
    md += "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
    std::array<int, 4> per_class{};
    for (const auto& s : shapes) {
      const auto& t = s.shape;
      const auto cls = genesis::zingg_class(t.elongation(), t.flatness());
      ++per_class[static_cast<std::size_t>(cls)];
      std::vector<Vec3> mm(t.vertices.size());
      for (std::size_t i = 0; i < mm.size(); ++i) mm[i] = t.vertices[i] * t.source_sieve_size;
      const std::string file = s.name + ".ply";
      io::write_ply_mesh(
          (std::filesystem::path(request.out_dir) / file).string(), mm, t.triangles,
          {fmt::format("fragdem synthetic aggregate {} (seed {}), units mm", s.name, request.seed),
           fmt::format("zingg {} EI {:.3f} FI {:.3f}", genesis::zingg_name(cls), t.elongation(),
                       t.flatness())});
      md += fmt::format(
          "| {} | {} | {:.3f} | {:.3f} | {:.3f} | {:.3f} | {:.2f} | {} | {} | {} | {} | {:.3f} | "
          "{:.3f} | {:.2f} |\n",
          file, genesis::zingg_name(cls), t.elongation(), t.flatness(), s.drawn_elongation,
          s.drawn_flatness, t.box_extents[2] / t.box_extents[0], s.cuts, s.cloud.size(),
          t.vertices.size(), t.plane_h.size(), t.volume, t.equivalent_diameter(),
          t.source_sieve_size);
    }
    md += fmt::format("\nClasses: {} equant, {} elongated, {} flat, {} bladed.\n", per_class[0],
                      per_class[1], per_class[2], per_class[3]);
    io::write_file_atomic((std::filesystem::path(request.out_dir) / "README.md").string(), md);
    if (!request.quiet) {
      std::cout << "fragdem aggregates: " << shapes.size() << " templates in " << request.out_dir
                << "\n";
    }
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "fragdem aggregates: error: " << e.what() << "\n";
    return 2;
  }
}

}  // namespace fragdem::run
