#include "fragdem/io/csv_writer.hpp"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>

#include "fragdem/io/number_format.hpp"

namespace fragdem::io {

namespace fs = std::filesystem;

namespace {

std::FILE* open_or_throw(const std::string& path, const char* mode) {
  std::FILE* f = std::fopen(path.c_str(), mode);
  if (!f) throw std::runtime_error("cannot open " + path + ": " + std::strerror(errno));
  return f;
}

// Quotes a name holding a comma, quote or line break (a user-chosen wall name may).
std::string quoted(const std::string& name) {
  if (name.find_first_of(",\"\r\n") == std::string::npos) return name;
  std::string out = "\"";
  for (char c : name) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + '"';
}

}  // namespace

std::string CsvWriter::header_line(const std::vector<std::string>& columns) {
  std::string line;
  for (std::size_t k = 0; k < columns.size(); ++k) {
    if (k) line += ',';
    line += quoted(columns[k]);
  }
  return line;
}

CsvWriter::CsvWriter(std::string path, std::vector<std::string> columns, std::size_t flush_every,
                     std::FILE* file, std::size_t rows)
    : path_(std::move(path)),
      columns_(std::move(columns)),
      flush_every_(flush_every == 0 ? 1 : flush_every),
      file_(file),
      rows_(rows) {}

CsvWriter::CsvWriter(const std::string& path, std::vector<std::string> columns,
                     std::size_t flush_every)
    : CsvWriter(path, std::move(columns), flush_every, open_or_throw(path, "wb"), 0) {
  const std::string header = header_line(columns_) + '\n';
  std::fwrite(header.data(), 1, header.size(), file_.get());
  // The header goes out at once: a file with no header is useless even for a short run.
  flush();
}

CsvWriter CsvWriter::resume(const std::string& path, std::vector<std::string> columns,
                            std::size_t keep_rows, std::size_t flush_every) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot resume " + path + ": file missing");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  in.close();

  const std::string header = header_line(columns) + '\n';
  if (text.compare(0, header.size(), header) != 0) {
    throw std::runtime_error("cannot resume " + path +
                             ": its header differs from the columns "
                             "of this run");
  }
  // Walk over `keep_rows` complete lines; a partial line (cut by a kill) does not count.
  std::size_t end = header.size();
  for (std::size_t r = 0; r < keep_rows; ++r) {
    const std::size_t nl = text.find('\n', end);
    if (nl == std::string::npos) {
      throw std::runtime_error("cannot resume " + path + ": it holds " + std::to_string(r) +
                               " complete rows, the checkpoint expects " +
                               std::to_string(keep_rows));
    }
    end = nl + 1;
  }
  fs::resize_file(path, end);
  return CsvWriter(path, std::move(columns), flush_every, open_or_throw(path, "ab"), keep_rows);
}

void CsvWriter::write_row(std::span<const double> values) {
  if (values.size() != columns_.size()) {
    throw std::invalid_argument(path_ + ": row of " + std::to_string(values.size()) +
                                " values for " + std::to_string(columns_.size()) + " columns");
  }
  line_.clear();
  for (std::size_t k = 0; k < values.size(); ++k) {
    if (k) line_ += ',';
    append_number(line_, values[k]);
  }
  line_ += '\n';
  if (std::fwrite(line_.data(), 1, line_.size(), file_.get()) != line_.size()) {
    throw std::runtime_error("cannot write " + path_ + ": " + std::strerror(errno));
  }
  ++rows_;
  if (++unflushed_ >= flush_every_) flush();
}

void CsvWriter::flush() {
  if (file_) std::fflush(file_.get());  // a moved-from writer has no file
  unflushed_ = 0;
}

}  // namespace fragdem::io
