// [[generate]] kind = "random_fill": the region, the size distribution, how many grains, and the
// placement options, each checked where the user wrote it.  Two choices inside the entry
// select further keys (region: cylinder or box; sizes: normal, uniform or table); a key that
// belongs to another choice is reported like a key of another kind, and a key a choice needs is
// reported missing.  The placement itself runs when the world is built, because only then is it
// known whether every grain found room (lab/random_fill_generator.hpp).
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <initializer_list>
#include <sstream>
#include <stdexcept>
#include <system_error>

#include "fragdem/io/scenario_sections.hpp"

namespace fragdem::io {
namespace {

// More grains than this is a typing error rather than a simulation (as for hcp_cluster balls).
constexpr double kMaxGrains = 5e7;

// The position of the key itself (not of its value), where "does not apply" is reported.
SourcePosition key_position(const TableReader& r, std::string_view key) {
  for (auto&& [k, v] : r.table())
    if (k.str() == key) return r.issues().position(k.source());
  return r.where();
}

// Reports each key present that the choice `selector = value` does not use.
void reject_keys(const TableReader& r, std::initializer_list<std::string_view> keys,
                 std::string_view selector, std::string_view value, std::string_view used_with) {
  for (const auto key : keys)
    if (r.has(key))
      r.issues().add(key_position(r, key), r.key_path(key),
                     fmt::format("does not apply to {} = \"{}\"; it is used with {}", selector,
                                 value, used_with));
}

// A key that the current choice requires: reported missing (at the entry) when absent.
std::optional<double> required_quantity(const TableReader& r, std::string_view key,
                                        std::string_view needed_by) {
  if (!r.has(key)) {
    r.report(key, fmt::format("missing required key `{}` for {}; expected {}", key, needed_by,
                              expectation(r.spec(key).dimension)));
    return std::nullopt;
  }
  return r.quantity(key);
}

std::optional<Vec3> required_vector(const TableReader& r, std::string_view key,
                                    std::string_view needed_by) {
  if (!r.has(key)) {
    r.report(key, fmt::format("missing required key `{}` for {}; expected a vector of lengths, "
                              "e.g. \"0 0 0 mm\"",
                              key, needed_by));
    return std::nullopt;
  }
  return r.vector(key);
}

// genesis messages start with the function or kind they come from ("normal sizes: ..."); the
// key path already says where, so that prefix is dropped.
std::string without_prefix(const std::string& message, std::string_view prefix) {
  return message.starts_with(prefix) ? message.substr(prefix.size()) : message;
}

std::optional<genesis::FillRegion> read_region(const TableReader& r) {
  const auto region = r.choice("region");
  if (!region) return std::nullopt;
  if (*region == "cylinder") {
    reject_keys(r, {"min", "max"}, "region", "cylinder", "region = \"box\"");
    genesis::FillCylinder cyl;
    const auto centre = r.vector("center");
    const auto radius = required_quantity(r, "radius", "region = \"cylinder\"");
    const auto height = required_quantity(r, "height", "region = \"cylinder\"");
    if ((r.has("center") && !centre) || !radius || !height) return std::nullopt;
    cyl.base_centre = centre.value_or(Vec3::Zero());
    cyl.radius = *radius;
    cyl.height = *height;
    return cyl;
  }
  reject_keys(r, {"center", "radius", "height"}, "region", "box", "region = \"cylinder\"");
  const auto lo = required_vector(r, "min", "region = \"box\"");
  const auto hi = required_vector(r, "max", "region = \"box\"");
  if (!lo || !hi) return std::nullopt;
  for (int axis = 0; axis < 3; ++axis) {
    if ((*hi)[axis] > (*lo)[axis]) continue;
    r.report("max", fmt::format("max {} m is not above min {} m along {}; expected max > min on "
                                "every axis",
                                (*hi)[axis], (*lo)[axis], "xyz"[axis]));
    return std::nullopt;
  }
  return genesis::FillBox{*lo, *hi};
}

// sizes = "table": the by-mass grading of a CSV file next to the scenario.
std::optional<genesis::SizeDistribution> read_psd_file(const TableReader& r, ReadContext& c,
                                                       RandomFillGenerator& g) {
  if (!r.has("psd_file")) {
    r.report("psd_file",
             "missing required key `psd_file` for sizes = \"table\"; expected the "
             "path of a CSV grading, relative to the scenario file");
    return std::nullopt;
  }
  const auto path = r.string("psd_file");
  if (!path) return std::nullopt;
  std::filesystem::path resolved(*path);
  if (resolved.is_relative()) resolved = c.base_dir / resolved;
  g.psd_file = resolved.lexically_normal().string();
  // A regular file only: opening a FIFO or device could block or never end.
  std::error_code ec;
  std::ifstream in(resolved, std::ios::binary);
  if (!std::filesystem::is_regular_file(resolved, ec) || !in) {
    r.report("psd_file", fmt::format("cannot read \"{}\" (resolved to \"{}\"); expected a "
                                     "readable CSV file, relative to the scenario file",
                                     *path, g.psd_file));
    return std::nullopt;
  }
  std::ostringstream text;
  text << in.rdbuf();
  try {
    return genesis::parse_psd_csv(text.str());
  } catch (const std::invalid_argument& e) {
    // e.what() is "line N: ...", N the line of the CSV file.
    r.report("psd_file",
             fmt::format("\"{}\" {}; expected a header `diameter,percent_passing`, then rows of "
                         "diameter [m] and cumulative percent passing by mass, from 0 to 100",
                         *path, e.what()));
    return std::nullopt;
  }
}

std::optional<genesis::SizeDistribution> read_normal(const TableReader& r, RandomFillGenerator& g) {
  const bool by_grading = r.has("uniformity") || r.has("d50");
  const bool by_moments = r.has("mean_diameter") || r.has("sd_diameter");
  if (by_grading && by_moments) {
    r.report(r.has("uniformity") ? "uniformity" : "d50",
             "both a grading (uniformity, d50) and moments (mean_diameter, sd_diameter) given; "
             "expected one of the two pairs");
    return std::nullopt;
  }
  genesis::NormalSizes n;
  if (by_grading) {
    const auto cu = required_quantity(r, "uniformity", "sizes = \"normal\" with d50");
    const auto d50 = required_quantity(r, "d50", "sizes = \"normal\" with uniformity");
    if (!cu || !d50) return std::nullopt;
    try {
      const auto fit = genesis::normal_sd_for_uniformity(*d50, *cu);
      n.mean = fit.mean;
      n.sd = fit.sd;
    } catch (const std::invalid_argument& e) {
      r.report("uniformity", without_prefix(e.what(), "normal_sd_for_uniformity: ") +
                                 "; expected a narrower grading, or sizes = \"table\"");
      return std::nullopt;
    }
    g.uniformity = cu;
    g.d50 = d50;
  } else {
    const std::string needed = "sizes = \"normal\" (or give uniformity and d50)";
    const auto mean = required_quantity(r, "mean_diameter", needed);
    const auto sd = required_quantity(r, "sd_diameter", needed);
    if (!mean || !sd) return std::nullopt;
    n.mean = *mean;
    n.sd = *sd;
  }
  if (r.has("min_diameter")) {
    n.min = r.quantity("min_diameter");
    if (!n.min) return std::nullopt;
  }
  if (r.has("max_diameter")) {
    n.max = r.quantity("max_diameter");
    if (!n.max) return std::nullopt;
  }
  genesis::SizeDistribution sizes{n};
  try {
    sizes.validate();
  } catch (const std::invalid_argument& e) {
    // Only a truncation can make a valid mean and sd unusable.
    const std::string_view key = r.has("min_diameter")   ? "min_diameter"
                                 : r.has("max_diameter") ? "max_diameter"
                                                         : "sizes";
    r.report(key, without_prefix(e.what(), "normal sizes: ") +
                      "; expected min_diameter < max_diameter around the mean");
    return std::nullopt;
  }
  return sizes;
}

std::optional<genesis::SizeDistribution> read_uniform(const TableReader& r) {
  const auto lo = required_quantity(r, "min_diameter", "sizes = \"uniform\"");
  const auto hi = required_quantity(r, "max_diameter", "sizes = \"uniform\"");
  if (!lo || !hi) return std::nullopt;
  if (*lo <= 0) {
    r.report("min_diameter", fmt::format("out of range: expected a value > 0 for sizes = "
                                         "\"uniform\", got {}",
                                         *lo));
    return std::nullopt;
  }
  if (*hi < *lo) {
    r.report("max_diameter", fmt::format("max_diameter {} m is below min_diameter {} m; expected "
                                         "max_diameter >= min_diameter",
                                         *hi, *lo));
    return std::nullopt;
  }
  return genesis::SizeDistribution{genesis::UniformSizes{*lo, *hi}};
}

std::optional<genesis::SizeDistribution> read_sizes(const TableReader& r, ReadContext& c,
                                                    RandomFillGenerator& g) {
  const auto sizes = r.choice("sizes");
  if (!sizes) return std::nullopt;
  if (*sizes == "normal") {
    reject_keys(r, {"psd_file"}, "sizes", "normal", "sizes = \"table\"");
    return read_normal(r, g);
  }
  reject_keys(r, {"mean_diameter", "sd_diameter", "uniformity", "d50"}, "sizes", *sizes,
              "sizes = \"normal\"");
  if (*sizes == "uniform") {
    reject_keys(r, {"psd_file"}, "sizes", "uniform", "sizes = \"table\"");
    return read_uniform(r);
  }
  reject_keys(r, {"min_diameter", "max_diameter"}, "sizes", "table",
              "sizes = \"normal\", \"uniform\"");
  return read_psd_file(r, c, g);
}

std::optional<genesis::FillTarget> read_target(const TableReader& r) {
  const bool count = r.has("count"), fraction = r.has("solid_fraction");
  if (count && fraction) {
    r.report("solid_fraction", "both count and solid_fraction given; expected exactly one");
    return std::nullopt;
  }
  if (!count && !fraction) {
    r.report("count",
             "missing required key: expected `count = N` (grains) or `solid_fraction` "
             "(of the region volume)");
    return std::nullopt;
  }
  if (count) {
    const auto n = r.integer("count");
    if (!n) return std::nullopt;
    return genesis::GrainCount{static_cast<std::size_t>(*n)};
  }
  const auto phi = r.quantity("solid_fraction");
  if (!phi) return std::nullopt;
  return genesis::SolidFraction{*phi};
}

// Checks that need region, sizes and target together.
void check_fill(const TableReader& r, const RandomFillGenerator& g) {
  const double gap = g.options.min_gap;
  const double d_max = g.sizes.max_diameter();
  double room = 0;  // largest sphere diameter the region holds with its clearance
  if (const auto* cyl = std::get_if<genesis::FillCylinder>(&g.region))
    room = std::min(2 * cyl->radius, cyl->height) - 2 * gap;
  else
    room = (std::get<genesis::FillBox>(g.region).hi - std::get<genesis::FillBox>(g.region).lo)
               .minCoeff() -
           2 * gap;
  if (d_max > room)
    r.report("region", fmt::format("the largest grain ({} m, with min_gap {} m on each side) does "
                                   "not fit in the region ({} m across at its narrowest); expected "
                                   "a larger region or smaller grains",
                                   d_max, gap, room + 2 * gap));
  const double grains = std::holds_alternative<genesis::GrainCount>(g.target)
                            ? static_cast<double>(std::get<genesis::GrainCount>(g.target).count)
                            : std::get<genesis::SolidFraction>(g.target).fraction *
                                  genesis::region_volume(g.region) / g.sizes.mean_volume();
  if (grains > kMaxGrains)
    r.report(std::holds_alternative<genesis::GrainCount>(g.target) ? "count" : "solid_fraction",
             fmt::format("about {:.3g} grains; expected at most {:.0e} (larger grains, a smaller "
                         "region or a lower solid_fraction)",
                         grains, kMaxGrains));
}

}  // namespace

void read_random_fill(const TableReader& r, ReadContext& c, const std::string& material) {
  RandomFillGenerator g;
  g.material = material;
  g.where = r.where();
  if (auto v = r.vector("velocity")) g.velocity = *v;
  if (auto v = r.quantity("min_gap")) g.options.min_gap = *v;
  if (auto v = r.integer("max_attempts"))
    g.options.max_attempts = static_cast<std::size_t>(std::min<std::int64_t>(*v, 1'000'000'000));
  const auto region = read_region(r);
  const auto sizes = read_sizes(r, c, g);
  const auto target = read_target(r);
  if (!region || !sizes || !target) return;
  g.region = *region;
  g.sizes = *sizes;
  g.target = *target;
  check_fill(r, g);
  c.scenario.generators.emplace_back(std::move(g));
}

}  // namespace fragdem::io
