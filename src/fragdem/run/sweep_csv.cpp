#include "fragdem/run/sweep_csv.hpp"

#include <fmt/format.h>

namespace fragdem::run {

std::string run_dir_name(int index) { return fmt::format("run_{:04d}", index); }

}  // namespace fragdem::run
