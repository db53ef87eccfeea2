#include "fragdem/io/json_file.hpp"

#include <exception>
#include <fstream>

#include "fragdem/io/atomic_file.hpp"

namespace fragdem::io {

void write_json_atomic(const std::string& path, const nlohmann::json& value) {
  // Non-UTF-8 bytes (e.g. from a file name) are replaced rather than thrown on: losing a
  // run's summary over one odd character would be worse than a replacement character.
  std::string text = value.dump(2, ' ', false, nlohmann::json::error_handler_t::replace);
  text += '\n';
  write_file_atomic(path, text);
}

std::optional<nlohmann::json> read_json(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) return std::nullopt;
  try {
    return nlohmann::json::parse(in);
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

}  // namespace fragdem::io
