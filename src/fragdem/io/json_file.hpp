// run.json and other JSON outputs, written atomically so that an interrupted run still
// leaves a parseable file (see atomic_file.hpp).
#pragma once
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

namespace fragdem::io {

// Pretty-prints `value` (2-space indent, trailing newline) to `path` via temp + rename.
void write_json_atomic(const std::string& path, const nlohmann::json& value);

// The document in `path`; nullopt if the file is missing or not valid JSON.
std::optional<nlohmann::json> read_json(const std::filesystem::path& path);

}  // namespace fragdem::io
