#include "fragdem/run/run_directory.hpp"

#include <fmt/format.h>
#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <fstream>
#include <optional>
#include <sstream>

#include "fragdem/io/json_file.hpp"
#include "fragdem/run/checkpoint.hpp"
#include "fragdem/run/provenance.hpp"

namespace fragdem::run {

namespace fs = std::filesystem;

namespace {

// Field 22 of /proc/PID/stat: the process's start time in clock ticks since boot.  The
// command name (field 2) may hold spaces and parentheses, so fields are counted after the
// last ')'.
std::optional<std::string> process_start_ticks(long long pid) {
  std::ifstream in(fmt::format("/proc/{}/stat", pid));
  if (!in) return std::nullopt;
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto close = text.rfind(')');
  if (close == std::string::npos) return std::nullopt;
  std::istringstream rest(text.substr(close + 1));
  std::string field;
  for (int k = 3; k <= 22 && rest >> field; ++k)
    if (k == 22) return field;
  return std::nullopt;
}

bool checkpoint_complete(const fs::path& cdir) {
  return fs::exists(cdir / "state.bin") && fs::exists(cdir / "meta.json") &&
         fs::exists(cdir / "scenario.toml");
}

// The outputs of a run written before manifests existed (fixed names and prefixes).
bool legacy_output(const fs::path& rel) {
  const std::string name = rel.filename().string();
  const std::string parent = rel.parent_path().string();
  if (parent.empty())
    for (const char* n : {"run.json", "history.csv", "snapshots.pvd", "fragments.csv",
                          "bond_breaks.csv", "grain_breaks.csv", "shape.csv"})
      if (name == n) return true;
  const auto starts = [&](const char* p) { return name.rfind(p, 0) == 0; };
  if (parent == "snapshots") return starts("particles_") || starts("walls_");
  if (parent == "cracks") return starts("cracks_");
  if (parent == "fragments") return starts("fragments_");
  if (parent == "psd") return starts("psd_") || name == "initial.csv";
  return false;
}

void remove_empty_folders(const fs::path& dir) {
  for (const char* sub : {"snapshots", "cracks", "fragments", "psd", "checkpoint", "checkpoint.new",
                          "checkpoint.old"}) {
    std::error_code ec;
    if (fs::is_directory(dir / sub) && fs::is_empty(dir / sub, ec)) fs::remove(dir / sub, ec);
  }
}

}  // namespace

nlohmann::json process_identity() {
  nlohmann::json j = {{"host", host_name()}, {"pid", static_cast<long long>(getpid())}};
  if (auto t = process_start_ticks(getpid())) j["process_start"] = *t;
  return j;
}

std::optional<bool> process_alive(const nlohmann::json& identity) {
  if (!identity.is_object() || !identity.contains("pid") || !identity.contains("host"))
    return false;
  if (identity["host"] != host_name()) return std::nullopt;
  const auto pid = identity["pid"].get<long long>();
  if (pid <= 0) return false;
  if (::kill(static_cast<pid_t>(pid), 0) != 0 && errno != EPERM) return false;
  // The pid exists; it is the same process only if it started at the recorded time.
  if (identity.contains("process_start")) {
    const auto now = process_start_ticks(pid);
    if (now && *now != identity["process_start"].get<std::string>()) return false;
  }
  return true;
}

RunDirectoryState inspect_run_directory(const fs::path& dir) {
  RunDirectoryState s;
  s.status = "none";
  if (!fs::is_directory(dir)) return s;
  s.has_checkpoint =
      checkpoint_complete(dir / "checkpoint") || checkpoint_complete(dir / "checkpoint.old");
  const bool has_json = fs::exists(dir / "run.json");
  s.holds_run = has_json || s.has_checkpoint || fs::exists(dir / kManifestName) ||
                fs::exists(dir / "history.csv");
  if (!has_json) {
    if (s.holds_run) s.status = "unknown";
    return s;
  }
  auto j = io::read_json(dir / "run.json");
  if (!j || !j->is_object()) {
    s.status = "unknown";
    s.detail = "run.json is not valid JSON";
    return s;
  }
  s.run_json = *j;
  s.status = j->value("status", std::string("unknown"));
  if (s.status == "running") {
    const auto process = j->value("process", nlohmann::json::object());
    const auto alive = process_alive(process);
    s.detail = fmt::format("pid {} on {}, last heartbeat {}", process.value("pid", -1LL),
                           process.value("host", std::string("?")),
                           j->value("heartbeat_at", std::string("?")));
    if (alive && *alive) {
      s.alive = true;
    } else if (alive) {
      s.stale = true;
    } else {
      // Another host: its heartbeat is the only sign of life (written at least every minute).
      s.detail += " (another host: judge by the heartbeat)";
    }
  } else if (j->contains("message")) {
    s.detail = (*j)["message"].get<std::string>();
  }
  return s;
}

void prepare_output_directory(const fs::path& dir, bool overwrite,
                              const std::string& scenario_file) {
  const auto state = inspect_run_directory(dir);
  if (state.holds_run) {
    if (state.alive)
      throw DirectoryRefused(
          fmt::format("{} holds a run that is still running ({}); wait for it, or stop it first",
                      dir.string(), state.detail));
    if (!overwrite) {
      const std::string what = state.stale ? "a stale run (status running, but its process is gone)"
                                           : fmt::format("a {} run", state.status);
      std::string hint =
          state.has_checkpoint
              ? fmt::format("continue it with `fragdem resume {}`, or ", dir.string())
              : std::string("it has no checkpoint to `fragdem resume`; ");
      throw DirectoryRefused(
          fmt::format("{} holds {}; nothing was changed.\n  {}start over with `fragdem run {} "
                      "--out {} --overwrite` "
                      "(removes only the files fragdem wrote there), or choose another --out",
                      dir.string(), what, hint, scenario_file, dir.string()));
    }
    remove_run_outputs(dir);
  }
  fs::create_directories(dir);
}

void check_resumable(const fs::path& dir) {
  const auto state = inspect_run_directory(dir);
  if (state.alive)
    throw DirectoryRefused(fmt::format("{} is still running ({}); it cannot be resumed twice",
                                       dir.string(), state.detail));
  if (state.status == "completed")
    throw DirectoryRefused(
        fmt::format("{} holds a completed run: there is nothing to resume", dir.string()));
  if (!state.has_checkpoint)
    throw DirectoryRefused(
        fmt::format("no checkpoint in {} (status {}); start the run again with "
                    "`fragdem run FILE --out {} --overwrite`",
                    dir.string(), state.status, dir.string()));
}

OutputManifest::OutputManifest(fs::path dir) : dir_(std::move(dir)) {
  std::ifstream in(dir_ / kManifestName);
  for (std::string line; std::getline(in, line);)
    if (!line.empty() && line[0] != '#') files_.insert(line);
}

void OutputManifest::add(const fs::path& file) {
  if (dir_.empty()) return;
  fs::path rel = file.lexically_relative(dir_);
  if (rel.empty() || *rel.begin() == "..") rel = fs::relative(file, dir_);
  const std::string name = rel.generic_string();
  if (!files_.insert(name).second) return;
  const bool fresh = !fs::exists(dir_ / kManifestName);
  std::ofstream out(dir_ / kManifestName, std::ios::app);
  if (fresh)
    out << "# files fragdem wrote for the run in this folder; `fragdem run --overwrite` removes "
           "these only\n";
  out << name << '\n';
  if (!out) throw std::runtime_error("cannot write " + (dir_ / kManifestName).string());
}

void remove_run_outputs(const fs::path& dir) {
  std::error_code ec;
  if (fs::exists(dir / kManifestName)) {
    const OutputManifest manifest(dir);
    for (const auto& f : manifest.files()) {
      const fs::path rel(f);
      if (rel.is_absolute() || (!rel.empty() && *rel.begin() == ".."))
        continue;  // never outside the folder
      fs::remove(dir / rel, ec);
    }
    fs::remove(dir / kManifestName, ec);
  } else {
    for (auto it = fs::recursive_directory_iterator(dir, ec);
         it != fs::recursive_directory_iterator(); it.increment(ec)) {
      const fs::path rel = it->path().lexically_relative(dir);
      if (it->is_regular_file() && legacy_output(rel)) fs::remove(it->path(), ec);
    }
  }
  fs::remove(dir / "run.json", ec);
  remove_checkpoints(dir.string());
  remove_empty_folders(dir);
}

}  // namespace fragdem::run
