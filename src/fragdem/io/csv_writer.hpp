// A CSV file of doubles with a one-line header: history.csv and similar time series.
// Numbers are written in their shortest exact form (number_format.hpp), so a reader gets
// back the very doubles the run computed.  Rows are flushed every `flush_every` rows so
// that a killed run leaves at most that many rows unwritten, and a partial last line at most.
//
// After `fragdem resume`, the file may hold rows written after the checkpoint was taken;
// resume() cuts it back to the rows the checkpoint knows about, so that the resumed run
// appends the same rows an uninterrupted run would have written, with no duplicates.
#pragma once
#include <cstdio>
#include <memory>
#include <span>
#include <string>
#include <vector>

namespace fragdem::io {

class CsvWriter {
 public:
  // Creates (or truncates) `path` and writes the header line.  Throws std::runtime_error.
  CsvWriter(const std::string& path, std::vector<std::string> columns, std::size_t flush_every = 1);

  // Reopens `path` for appending, keeping the header and the first `keep_rows` data rows and
  // cutting everything after them.  Throws std::runtime_error if the file is missing, its
  // header differs from `columns`, or it holds fewer than `keep_rows` complete rows.
  static CsvWriter resume(const std::string& path, std::vector<std::string> columns,
                          std::size_t keep_rows, std::size_t flush_every = 1);

  CsvWriter(CsvWriter&&) noexcept = default;
  CsvWriter& operator=(CsvWriter&&) noexcept = default;
  ~CsvWriter() = default;  // closing the file flushes it

  // One row, one value per column.  Throws std::invalid_argument on a count mismatch.
  void write_row(std::span<const double> values);
  void flush();

  [[nodiscard]] std::size_t rows() const { return rows_; }  // data rows in the file
  [[nodiscard]] const std::vector<std::string>& columns() const { return columns_; }
  [[nodiscard]] const std::string& path() const { return path_; }

  // The header line (no newline), column names quoted where RFC 4180 requires it.
  [[nodiscard]] static std::string header_line(const std::vector<std::string>& columns);

 private:
  struct FileCloser {
    void operator()(std::FILE* f) const { std::fclose(f); }
  };
  CsvWriter(std::string path, std::vector<std::string> columns, std::size_t flush_every,
            std::FILE* file, std::size_t rows);

  std::string path_;
  std::vector<std::string> columns_;
  std::size_t flush_every_ = 1;
  std::unique_ptr<std::FILE, FileCloser> file_;
  std::size_t rows_ = 0;
  std::size_t unflushed_ = 0;
  std::string line_;  // reused between rows to avoid an allocation per row
};

}  // namespace fragdem::io
