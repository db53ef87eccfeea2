// A run's output directory: what it holds, who wrote it, and the rule that a new run never
// replaces an earlier one unless told to.  `fragdem run` into a directory that holds a run
// (a run.json, a checkpoint or a manifest) is refused; with --overwrite only the files that
// fragdem wrote for that run, listed in its manifest, are removed, so files a user put there
// survive.  A "running" run.json carries the host, the process id and its start time, and a
// heartbeat, so that a run whose process is gone (SIGKILL, the OOM killer, a batch system's
// hard limit) is told apart from a live one: it is "stale".
#pragma once
#include <filesystem>
#include <nlohmann/json.hpp>
#include <set>
#include <stdexcept>
#include <string>

namespace fragdem::run {

inline constexpr const char* kManifestName = "fragdem_manifest.txt";

// Thrown when a run may not start in, or resume, a directory (exit code 2).
class DirectoryRefused : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct RunDirectoryState {
  bool holds_run = false;       // run.json, checkpoint/ or the manifest
  bool has_checkpoint = false;  // checkpoint/ (or the kept previous one) is complete
  std::string status;           // run.json's status; "none" without a run.json
  bool stale = false;           // status "running" but its process is gone
  bool alive = false;           // status "running" and its process runs (on this host)
  std::string detail;           // one line: pid, host, heartbeat, message
  nlohmann::json run_json;      // the document, or null
};

RunDirectoryState inspect_run_directory(const std::filesystem::path& dir);

// Readies `dir` for a new run: creates it, or refuses (DirectoryRefused) when it holds a run
// and `overwrite` is false, or when a live process runs in it.  With `overwrite`, removes the
// earlier run's files (manifest, run.json, checkpoint) and nothing else.  `scenario_file` and
// `dir` go into the refusal's message, which names `fragdem resume` and `--overwrite`.
void prepare_output_directory(const std::filesystem::path& dir, bool overwrite,
                              const std::string& scenario_file);

// Refuses (DirectoryRefused) to resume a directory whose run is alive or has no checkpoint.
void check_resumable(const std::filesystem::path& dir);

// The files fragdem wrote in a run directory: one path per line, relative to the directory,
// in DIR/fragdem_manifest.txt; appended as files appear.
class OutputManifest {
 public:
  OutputManifest() = default;
  explicit OutputManifest(std::filesystem::path dir);  // reads the list already there

  // `file`: inside the directory, absolute or as the directory's path was given.
  void add(const std::filesystem::path& file);
  [[nodiscard]] const std::set<std::string>& files() const { return files_; }

 private:
  std::filesystem::path dir_;
  std::set<std::string> files_;
};

// Removes the files that the manifest of `dir` lists (and the manifest), run.json and the
// checkpoint, then every folder those left empty.  A directory written before manifests
// existed has none: then the fixed names and patterns of fragdem's outputs are removed.
void remove_run_outputs(const std::filesystem::path& dir);

// This process's identity in run.json: host, pid and the process's start time (a pid is
// reused, a pid with its start time is not).
nlohmann::json process_identity();
// Whether the process that `identity` describes runs: nullopt when it ran on another host.
std::optional<bool> process_alive(const nlohmann::json& identity);

}  // namespace fragdem::run
