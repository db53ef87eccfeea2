// CsvWriter: exact round trip of doubles, integers without exponent, truncate on resume.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "fragdem/io/csv_writer.hpp"

namespace fs = std::filesystem;
using fragdem::io::CsvWriter;

namespace {

fs::path temp_file(const std::string& name) {
  const auto* info = testing::UnitTest::GetInstance()->current_test_info();
  const fs::path dir = fs::temp_directory_path() /
                       ("fragdem_" + std::string(info->test_suite_name()) + "_" + info->name());
  fs::create_directories(dir);
  return dir / name;
}

std::vector<std::string> read_lines(const fs::path& p) {
  std::ifstream in(p);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  for (std::string cell; std::getline(ss, cell, ',');) out.push_back(cell);
  return out;
}

}  // namespace

TEST(CsvWriter, RoundTripsDoublesBitForBit) {
  const std::vector<double> values = {0.1,
                                      1.0 / 3.0,
                                      -2.718281828459045,
                                      1e-300,
                                      std::numeric_limits<double>::denorm_min(),
                                      std::numeric_limits<double>::max(),
                                      std::numeric_limits<double>::lowest(),
                                      -0.0,
                                      6.02214076e23,
                                      9007199254740993.0,  // above 2^53
                                      123456.789e-12};
  std::vector<std::string> cols;
  for (std::size_t k = 0; k < values.size(); ++k) {
    std::string name = "c";  // appended: GCC 12 reports a false -Wstringop-overflow on `+`
    name += std::to_string(k);
    cols.push_back(name);
  }
  const fs::path path = temp_file("roundtrip.csv");
  {
    CsvWriter csv(path.string(), cols);
    csv.write_row(values);
    EXPECT_EQ(csv.rows(), 1u);
  }
  const auto lines = read_lines(path);
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_EQ(lines[0], CsvWriter::header_line(cols));
  const auto cells = split(lines[1]);
  ASSERT_EQ(cells.size(), values.size());
  for (std::size_t k = 0; k < values.size(); ++k) {
    const double back = std::strtod(cells[k].c_str(), nullptr);
    EXPECT_EQ(std::bit_cast<std::uint64_t>(back), std::bit_cast<std::uint64_t>(values[k]))
        << "column " << k << " text " << cells[k];
  }
}

TEST(CsvWriter, IntegersHaveNoExponent) {
  const fs::path path = temp_file("ints.csv");
  {
    CsvWriter csv(path.string(), {"step", "particles", "contacts", "nan"});
    csv.write_row(
        std::vector<double>{1e6, 123456789012.0, 0.0, std::numeric_limits<double>::quiet_NaN()});
  }
  const auto lines = read_lines(path);
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_EQ(lines[1], "1000000,123456789012,0,nan");
}

TEST(CsvWriter, QuotesNamesThatNeedIt) {
  EXPECT_EQ(CsvWriter::header_line({"a", "wall.x,y.fx", "q\"t"}), "a,\"wall.x,y.fx\",\"q\"\"t\"");
}

TEST(CsvWriter, RejectsWrongRowLength) {
  CsvWriter csv(temp_file("bad.csv").string(), {"a", "b"});
  EXPECT_THROW(csv.write_row(std::vector<double>{1.0}), std::invalid_argument);
}

TEST(CsvWriter, ResumeTruncatesRowsAfterTheCheckpoint) {
  const fs::path path = temp_file("history.csv");
  const std::vector<std::string> cols = {"time", "step"};
  {
    CsvWriter csv(path.string(), cols, /*flush_every=*/4);
    for (int k = 0; k < 10; ++k) csv.write_row(std::vector<double>{k * 0.5, double(k)});
  }
  // A kill during a write leaves a partial last line; it must go too.
  { std::ofstream(path, std::ios::app) << "5.5,1"; }
  {
    CsvWriter csv = CsvWriter::resume(path.string(), cols, /*keep_rows=*/6);
    EXPECT_EQ(csv.rows(), 6u);
    csv.write_row(std::vector<double>{6.0, 100});
    csv.write_row(std::vector<double>{6.5, 101});
    EXPECT_EQ(csv.rows(), 8u);
  }
  const auto lines = read_lines(path);
  ASSERT_EQ(lines.size(), 9u);
  EXPECT_EQ(lines[0], "time,step");
  EXPECT_EQ(lines[1], "0,0");
  EXPECT_EQ(lines[6], "2.5,5");
  EXPECT_EQ(lines[7], "6,100");
  EXPECT_EQ(lines[8], "6.5,101");
}

TEST(CsvWriter, ResumeRefusesMissingRowsOrOtherColumns) {
  const fs::path path = temp_file("short.csv");
  {
    CsvWriter csv(path.string(), {"a", "b"});
    csv.write_row(std::vector<double>{1, 2});
  }
  EXPECT_THROW(CsvWriter::resume(path.string(), {"a", "b"}, 2), std::runtime_error);
  EXPECT_THROW(CsvWriter::resume(path.string(), {"a", "c"}, 1), std::runtime_error);
  EXPECT_THROW(CsvWriter::resume((path.string() + ".none"), {"a", "b"}, 0), std::runtime_error);
  EXPECT_NO_THROW(CsvWriter::resume(path.string(), {"a", "b"}, 0));
  EXPECT_EQ(read_lines(path).size(), 1u);
}
