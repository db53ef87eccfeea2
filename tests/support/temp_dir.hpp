// A fresh, empty folder under the system's temporary directory for one test:
// <tmp>/fragdem_<name>, emptied first so that a test never reads an earlier run's files.
#pragma once
#include <filesystem>
#include <string>

namespace fragdem::test_support {

inline std::filesystem::path fresh_temp_dir(const std::string& name) {
  const std::filesystem::path d = std::filesystem::temp_directory_path() / ("fragdem_" + name);
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

}  // namespace fragdem::test_support
