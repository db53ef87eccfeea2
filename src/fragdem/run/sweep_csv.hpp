// Names of a sweep's output (the CSV dialect itself: io/csv_table.hpp).
#pragma once
#include <string>

#include "fragdem/io/csv_table.hpp"

namespace fragdem::run {

using io::csv_field;
using io::csv_line;
using io::CsvTable;
using io::parse_csv;
using io::read_csv;

// The folder of run INDEX (summary.csv's `run` column) in a sweep's output: run_0001.
std::string run_dir_name(int index);

}  // namespace fragdem::run
