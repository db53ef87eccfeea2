// The CSV dialect of fragdem's tables (history.csv, summary.csv, ...; RFC 4180): fields separated
// by commas, a field holding a comma, quote or line break enclosed in double quotes with inner
// quotes doubled.  The one CSV reader and writer of the code: the sweep writes summary.csv with it,
// and `fragdem plot`, the lab reports and the energy estimate read tables back with it.
#pragma once
#include <string>
#include <string_view>
#include <vector>

namespace fragdem::io {

// One field, quoted when it must be.
std::string csv_field(std::string_view text);
// Fields joined by commas, each quoted when it must be, ending in '\n'.
std::string csv_line(const std::vector<std::string>& fields);

struct CsvTable {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;  // each padded or cut to header.size()

  // Index of a column, or -1.
  [[nodiscard]] int column(std::string_view name) const;
};

// Parses CSV text; the first record is the header.  A trailing partial line (a run killed
// mid-write) is kept if it parses.
CsvTable parse_csv(std::string_view text);
// Reads and parses a file; throws std::runtime_error when it cannot be read.
CsvTable read_csv(const std::string& path);

}  // namespace fragdem::io
