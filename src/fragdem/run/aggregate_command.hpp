// `fragdem aggregates`: writes the synthetic aggregate templates of genesis/
// synthetic_aggregates.hpp as PLY meshes (their convex hulls, in mm) and a README.md stating the
// procedure, the seed and each template's measured Zingg ratios, so that a concrete specimen can
// load them like scans (io/aggregate_library.hpp).  examples/chapter6/aggregates/ was made by
//   fragdem aggregates --out examples/chapter6/aggregates --count 20 --seed 6
// Exit codes: 0 done; 2 bad arguments or the directory cannot be written.
#pragma once
#include <cstdint>
#include <string>

namespace fragdem::run {

struct AggregateRequest {
  std::string out_dir;
  int count = 20;
  std::uint64_t seed = 6;
  bool quiet = false;
};

int run_aggregates(const AggregateRequest& request);

}  // namespace fragdem::run
