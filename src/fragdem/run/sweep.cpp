#include "fragdem/run/sweep.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <fmt/ranges.h>
#include <spawn.h>
#include <sys/file.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <sstream>
#include <thread>

#include "fragdem/core/digest.hpp"
#include "fragdem/core/error.hpp"
#include "fragdem/io/atomic_file.hpp"
#include "fragdem/io/json_file.hpp"
#include "fragdem/io/number_format.hpp"
#include "fragdem/io/scenario_json.hpp"
#include "fragdem/io/scenario_overrides.hpp"
#include "fragdem/io/scenario_reader.hpp"
#include "fragdem/run/run_directory.hpp"
#include "fragdem/run/sweep_csv.hpp"
#include "fragdem/run/sweep_plan.hpp"

extern char** environ;

namespace fragdem::run {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

constexpr int kExitAllCompleted = 0, kExitSomeNot = 1, kExitBadInput = 2, kExitInterrupted = 130;
constexpr std::size_t kMaxJobs = 4096;

// Children running now, for the signal handler to pass a Ctrl-C/SIGTERM on to.
std::array<std::atomic<pid_t>, kMaxJobs> g_children{};
std::atomic<int> g_signal{0};

extern "C" void on_sweep_signal(int sig) {
  g_signal.store(sig);
  for (auto& c : g_children)
    if (const pid_t p = c.load(); p > 0) kill(p, sig);
}

struct Row {
  std::string status = "pending";
  std::optional<int> exit_code;
  std::optional<double> wall_seconds;
  nlohmann::json results = nlohmann::json::object();
  std::string error;
};

std::string one_line(std::string s) {
  while (!s.empty() && (s.back() == '\n' || s.back() == '\r' || s.back() == ' ')) s.pop_back();
  std::string out;
  for (char c : s) {
    if (c == '\n')
      out += " | ";
    else if (c != '\r')
      out += c;
  }
  return out;
}

// The last lines a child wrote (its error messages), on one line.
std::string log_tail(const fs::path& log) {
  std::ifstream in(log, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  std::string text = s.str();
  constexpr std::size_t kMax = 2000;
  if (text.size() > kMax) text = "..." + text.substr(text.size() - kMax);
  return one_line(text);
}

std::string signal_text(int sig) {
  const char* name = sigabbrev_np(sig);
  const char* what = strsignal(sig);
  return fmt::format("killed by signal {} (SIG{}: {})", sig, name ? name : "?", what ? what : "?");
}

std::string cell(const nlohmann::json& v) {
  if (v.is_null()) return "";
  if (v.is_boolean()) return v.get<bool>() ? "1" : "0";
  if (v.is_number()) {
    std::string s;
    io::append_number(s, v.get<double>());
    return s;
  }
  if (v.is_string()) return v.get<std::string>();
  return v.dump();
}

// Removes what a run writes, so nothing stale is read as this run's result.
// A point's folder before it runs anew: the earlier run's files (its manifest's) and the
// sweep's log; the sweep owns the folder, so the run is then started with --overwrite.
void clear_run_outputs(const fs::path& dir) {
  std::error_code ec;
  remove_run_outputs(dir);
  fs::remove(dir / "log.txt", ec);
}

// "sweep value `KEY=VALUE`: error: ..." for issues placed on the (virtual) command line.
std::string describe_invalid(const ScenarioError& e, const SweepRun& run) {
  std::string out;
  for (const auto& issue : e.issues()) {
    std::string line;
    if (issue.where.file == io::kCommandLine && issue.where.line >= 1 &&
        static_cast<std::size_t>(issue.where.line) <= run.overrides.size()) {
      line = fmt::format("sweep value `{}`: error: ",
                         run.overrides[static_cast<std::size_t>(issue.where.line - 1)]);
      if (!issue.key_path.empty()) line += issue.key_path + ": ";
      line += issue.message;
    } else {
      line = issue.format();
    }
    out += (out.empty() ? "" : " | ") + one_line(line);
  }
  return out;
}

class Sweep {
 public:
  Sweep(const SweepRequest& request, SweepSpec spec)
      : request_(request), spec_(std::move(spec)), out_(request.out_dir) {}

  int run() {
    runs_ = plan_sweep_runs(spec_);
    rows_.assign(runs_.size(), Row{});
    identity_.assign(runs_.size(), "");
    if (const int code = validate(); code != 0) return code;
    fs::create_directories(out_);
    if (const int code = lock(); code != 0) return code;
    const int skipped = reuse_completed();
    if (skipped > 0)
      std::cout << "skipped " << skipped << " completed run" << (skipped == 1 ? "" : "s") << "\n";
    write_summary();
    execute();
    write_summary();
    return finish();
  }

 private:
  struct Child {
    std::size_t run = 0;
    std::size_t slot = 0;
    Clock::time_point started;
  };

  // Reads every combination with its overrides.  Returns 2 after printing when a swept key is
  // not a scenario key (a mistake in the [sweep] table, not a bad value).
  int validate() {
    std::map<std::size_t, ScenarioIssue> key_issues;
    std::map<int, std::pair<bool, std::string>> by_combination;  // valid?, error
    std::vector<std::string> keys;
    for (const auto& p : spec_.parameters) keys.push_back(p.key);
    for (std::size_t k = 0; k < runs_.size(); ++k) {
      SweepRun& run = runs_[k];
      // The point's identity: the scenario it makes (a replica differs by its seed).
      try {
        identity_[k] = io::scenario_identity(io::read_scenario_file(spec_.file, run.overrides));
      } catch (const std::exception&) {
        identity_[k] =
            digest_hex(fmt::format("{}", fmt::join(run.overrides, "\n")));  // invalid: by its text
      }
      run.dir = point_dir_name(keys, run, identity_[k]);
      auto it = by_combination.find(run.combination);
      if (it == by_combination.end()) {
        std::pair<bool, std::string> verdict{true, ""};
        try {
          (void)io::read_scenario_file(spec_.file, run.overrides);
        } catch (const ScenarioError& e) {
          verdict = {false, describe_invalid(e, run)};
          for (const auto& issue : e.issues()) {
            if (issue.where.file != io::kCommandLine || issue.where.line < 1 ||
                static_cast<std::size_t>(issue.where.line) > run.overrides.size())
              continue;
            const int p = run.override_parameter[static_cast<std::size_t>(issue.where.line - 1)];
            if (p < 0) continue;
            const auto& param = spec_.parameters[static_cast<std::size_t>(p)];
            if (issue.where.column > static_cast<int>(param.key.size()) + 1)
              continue;  // in the value
            key_issues.emplace(
                static_cast<std::size_t>(p),
                ScenarioIssue{param.where, fmt::format("sweep.parameters.\"{}\"", param.key),
                              fmt::format("not a key the scenario can set: {}", issue.message)});
          }
        } catch (const std::exception& e) {
          verdict = {false, one_line(e.what())};
        }
        it = by_combination.emplace(run.combination, verdict).first;
      }
      if (!it->second.first) {
        rows_[k].status = "invalid";
        rows_[k].error = it->second.second;
      }
    }
    if (!key_issues.empty()) {
      std::vector<ScenarioIssue> issues;
      for (auto& [p, issue] : key_issues) issues.push_back(std::move(issue));
      std::cerr << ScenarioError(std::move(issues)).what();
      return kExitBadInput;
    }
    return 0;
  }

  nlohmann::json sweep_record(std::size_t k) const {
    const SweepRun& run = runs_[k];
    nlohmann::json j = {{"scenario", fs::absolute(spec_.file).string()},
                        {"scenario_digest", spec_.scenario_digest},
                        {"overrides", run.overrides},
                        {"seed", run.seed},
                        {"threads", spec_.threads_per_run},
                        {"status", rows_[k].status}};
    if (rows_[k].exit_code) j["exit_code"] = *rows_[k].exit_code;
    if (rows_[k].wall_seconds) j["wall_seconds"] = *rows_[k].wall_seconds;
    if (!rows_[k].error.empty()) j["error"] = rows_[k].error;
    return j;
  }

  // One sweep at a time in a folder: a second one would run the same points at once.  The
  // lock is an flock on DIR/sweep.lock, which the kernel drops when the process ends however it
  // ends, so a killed sweep leaves no stale lock.
  int lock() {
    const fs::path path = out_ / "sweep.lock";
    lock_fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (lock_fd_ < 0)
      throw std::runtime_error("cannot open " + path.string() + ": " + std::strerror(errno));
    if (::flock(lock_fd_, LOCK_EX | LOCK_NB) != 0) {
      char pid[32] = {};
      (void)!::pread(lock_fd_, pid, sizeof pid - 1, 0);
      std::cerr << fmt::format(
          "fragdem sweep: another sweep (pid {}) is working in {}; wait for it to finish, "
          "or give this one another --out\n",
          one_line(pid), out_.string());
      return kExitBadInput;
    }
    const std::string me = std::to_string(getpid()) + "\n";
    (void)!::ftruncate(lock_fd_, 0);
    (void)!::pwrite(lock_fd_, me.data(), me.size(), 0);
    return 0;
  }

  // The completed runs in the sweep's folder by their identity (run.json scenario_identity),
  // whoever ran them: this sweep, an earlier one with other values, or a user by hand.
  std::map<std::string, fs::path> completed_by_identity() const {
    std::map<std::string, fs::path> found;
    std::error_code ec;
    for (const auto& entry : fs::directory_iterator(out_, ec)) {
      if (!entry.is_directory()) continue;
      const auto result = io::read_json(entry.path() / "run.json");
      if (!result || !result->is_object() || result->value("status", std::string()) != "completed")
        continue;
      const std::string id = result->value("scenario_identity", std::string());
      if (!id.empty()) found.emplace(id, entry.path());
    }
    return found;
  }

  // Marks the points already completed (in their folder or in any other of the sweep's);
  // notes interrupted or stopped ones to be resumed.  Clears the outputs of invalid runs.
  int reuse_completed() {
    int skipped = 0;
    const auto completed = completed_by_identity();
    for (std::size_t k = 0; k < runs_.size(); ++k) {
      const fs::path dir = out_ / runs_[k].dir;
      Row& row = rows_[k];
      if (row.status == "invalid") {
        if (fs::exists(dir)) clear_run_outputs(dir);
        fs::create_directories(dir);
        io::write_json_atomic((dir / "sweep.json").string(), sweep_record(k));
        continue;
      }
      if (const auto it = completed.find(identity_[k]); it != completed.end()) {
        const auto result = io::read_json(it->second / "run.json");
        runs_[k].dir = it->second.filename().string();
        row.status = "completed";
        row.exit_code = 0;
        if (result->contains("wall_seconds") && (*result)["wall_seconds"].is_number())
          row.wall_seconds = (*result)["wall_seconds"].get<double>();
        if (result->contains("results") && (*result)["results"].is_object())
          row.results = (*result)["results"];
        ++skipped;
        continue;
      }
      const auto state = inspect_run_directory(dir);
      const auto result = io::read_json(dir / "run.json");
      const bool same = result && result->is_object() &&
                        result->value("scenario_identity", std::string()) == identity_[k];
      if (same && state.has_checkpoint && !state.alive && state.status != "failed")
        resume_.insert(k);
    }
    return skipped;
  }

  std::vector<std::string> result_columns() const {
    std::set<std::string> keys;
    for (const auto& r : rows_)
      for (auto it = r.results.begin(); it != r.results.end(); ++it) keys.insert(it.key());
    return {keys.begin(), keys.end()};
  }

  void write_summary() const {
    const auto results = result_columns();
    std::vector<std::string> header{"run", "dir"};
    for (const auto& p : spec_.parameters) header.push_back(p.key);
    for (const char* c : {"seed", "status", "exit_code", "wall_seconds"}) header.emplace_back(c);
    header.insert(header.end(), results.begin(), results.end());
    header.emplace_back("error");
    std::string text = csv_line(header);
    for (std::size_t k = 0; k < runs_.size(); ++k) {
      const SweepRun& run = runs_[k];
      const Row& row = rows_[k];
      std::vector<std::string> f{std::to_string(run.index), run.dir};
      f.insert(f.end(), run.values.begin(), run.values.end());
      f.push_back(std::to_string(run.seed));
      f.push_back(row.status);
      f.push_back(row.exit_code ? std::to_string(*row.exit_code) : "");
      f.push_back(row.wall_seconds ? fmt::format("{:.3f}", *row.wall_seconds) : "");
      for (const auto& key : results)
        f.push_back(row.results.contains(key) ? cell(row.results[key]) : "");
      f.push_back(row.error);
      text += csv_line(f);
    }
    io::write_file_atomic((out_ / "summary.csv").string(), text);
  }

  std::string describe_values(std::size_t k) const {
    std::string s;
    const SweepRun& run = runs_[k];
    for (std::size_t p = 0; p < spec_.parameters.size(); ++p)
      s += fmt::format("{}={} ", spec_.parameters[p].key, run.values[p]);
    return s + fmt::format("seed={}", run.seed);
  }

  std::optional<pid_t> spawn(std::size_t k) {
    const SweepRun& run = runs_[k];
    const fs::path dir = out_ / run.dir;
    const bool resume = resume_.count(k) > 0;
    fs::create_directories(dir);
    if (!resume) clear_run_outputs(dir);
    rows_[k].status = "running";
    io::write_json_atomic((dir / "sweep.json").string(), sweep_record(k));

    std::vector<std::string> args{exe_};
    if (resume) {
      args.insert(args.end(), {"resume", dir.string(), "--quiet"});
    } else {
      args.insert(args.end(), {"run", spec_.file, "--out", dir.string(), "--quiet", "--overwrite",
                               "--threads", std::to_string(spec_.threads_per_run)});
      for (const auto& o : run.overrides) args.insert(args.end(), {"--set", o});
    }
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);

    const std::string log = (dir / "log.txt").string();
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
    posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log.c_str(),
                                     O_WRONLY | O_CREAT | (resume ? O_APPEND : O_TRUNC), 0644);
    posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
    // The child starts with default signal dispositions (our handler is not inherited by exec
    // anyway) and nothing blocked.
    posix_spawnattr_t attr;
    posix_spawnattr_init(&attr);
    sigset_t none, all_default;
    sigemptyset(&none);
    sigemptyset(&all_default);
    sigaddset(&all_default, SIGINT);
    sigaddset(&all_default, SIGTERM);
    posix_spawnattr_setsigmask(&attr, &none);
    posix_spawnattr_setsigdefault(&attr, &all_default);
    posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF);
    pid_t pid = 0;
    const int rc = posix_spawn(&pid, exe_.c_str(), &actions, &attr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    posix_spawnattr_destroy(&attr);
    if (rc != 0) {
      rows_[k].status = "crashed";
      rows_[k].error = fmt::format("could not start {}: {}", exe_, std::strerror(rc));
      io::write_json_atomic((dir / "sweep.json").string(), sweep_record(k));
      return std::nullopt;
    }
    return pid;
  }

  // Fills the row of a child that has ended.
  void collect(const Child& c, int wait_status) {
    const SweepRun& run = runs_[c.run];
    Row& row = rows_[c.run];
    const fs::path dir = out_ / run.dir;
    row.wall_seconds = std::chrono::duration<double>(Clock::now() - c.started).count();
    const auto result = io::read_json(dir / "run.json");
    if (result && result->is_object() && result->contains("results") &&
        (*result)["results"].is_object())
      row.results = (*result)["results"];
    if (WIFSIGNALED(wait_status)) {
      // Killed by the Ctrl-C/SIGTERM we passed on, before it had installed its own handler:
      // interrupted (and rerun next time, as it left no checkpoint), not crashed.
      const int sig = WTERMSIG(wait_status);
      row.status = sig == g_signal.load() ? "interrupted" : "crashed";
      row.exit_code.reset();
      row.error = signal_text(sig);
      const std::string tail = log_tail(dir / "log.txt");
      if (!tail.empty()) row.error += ": " + tail;
    } else {
      const int code = WEXITSTATUS(wait_status);
      row.exit_code = code;
      const std::string status =
          result && result->is_object() ? result->value("status", std::string()) : "";
      if (!status.empty() && status != "running") {
        row.status = status;
        row.error = status == "completed" ? "" : one_line(result->value("message", std::string()));
        if (status != "completed" && row.error.empty()) row.error = log_tail(dir / "log.txt");
      } else if (code == 2) {
        row.status = "invalid";
        row.error = log_tail(dir / "log.txt");
      } else {
        row.status = "crashed";
        row.error = fmt::format("exited with code {} {}", code,
                                status == "running" ? "while run.json still said \"running\""
                                                    : "without writing run.json");
        const std::string tail = log_tail(dir / "log.txt");
        if (!tail.empty()) row.error += ": " + tail;
      }
    }
    io::write_json_atomic((dir / "sweep.json").string(), sweep_record(c.run));
    ++finished_;
    if (!request_.quiet) {
      std::cout << fmt::format("[{}/{}] {} {} {:.2f} s  {}", finished_, to_run_, run.dir,
                               row.status, *row.wall_seconds, describe_values(c.run));
      if (!row.error.empty()) std::cout << "  " << row.error;
      std::cout << std::endl;
    }
  }

  void execute() {
    std::vector<std::size_t> queue;
    for (std::size_t k = 0; k < runs_.size(); ++k)
      if (rows_[k].status == "pending") queue.push_back(k);
    to_run_ = queue.size();
    if (!request_.quiet)
      for (std::size_t k = 0; k < runs_.size(); ++k)
        if (rows_[k].status == "invalid")
          std::cout << runs_[k].dir << " invalid (not run)  " << describe_values(k) << "  "
                    << rows_[k].error << "\n";
    if (queue.empty()) return;

    int jobs = request_.jobs >= 0 ? request_.jobs : spec_.jobs;
    if (jobs == 0) {
      const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
      jobs = std::max(1, static_cast<int>(cores) / spec_.threads_per_run);
    }
    const std::size_t max_jobs =
        std::min<std::size_t>({static_cast<std::size_t>(jobs), kMaxJobs, queue.size()});
    if (!request_.quiet)
      std::cout << fmt::format(
                       "sweep: {} run{} to do, {} at a time, {} thread{} each; outputs in {}",
                       queue.size(), queue.size() == 1 ? "" : "s", max_jobs, spec_.threads_per_run,
                       spec_.threads_per_run == 1 ? "" : "s", out_.string())
                << std::endl;

    std::error_code ec;
    const fs::path self = fs::read_symlink("/proc/self/exe", ec);
    exe_ = ec ? "/proc/self/exe" : self.string();

    using SigAction = struct sigaction;
    SigAction action{}, old_int{}, old_term{};
    action.sa_handler = on_sweep_signal;
    sigemptyset(&action.sa_mask);
    action.sa_flags = 0;  // no SA_RESTART: waitpid returns EINTR
    sigaction(SIGINT, &action, &old_int);
    sigaction(SIGTERM, &action, &old_term);
    g_signal.store(0);

    std::map<pid_t, Child> running;
    std::vector<bool> slot_used(max_jobs, false);
    std::size_t next = 0;
    for (;;) {
      while (g_signal.load() == 0 && next < queue.size() && running.size() < max_jobs) {
        const std::size_t k = queue[next++];
        std::size_t slot = 0;
        while (slot_used[slot]) ++slot;
        const auto pid = spawn(k);
        if (!pid) {
          ++finished_;
          write_summary();
          continue;
        }
        slot_used[slot] = true;
        g_children[slot].store(*pid);
        running[*pid] = Child{k, slot, Clock::now()};
        // A signal that came just before the store would have missed this child.
        if (const int sig = g_signal.load(); sig != 0) kill(*pid, sig);
      }
      if (running.empty()) break;
      int status = 0;
      const pid_t pid = waitpid(-1, &status, 0);
      if (pid < 0) {
        if (errno == EINTR) continue;
        break;  // ECHILD: nothing left (should not happen while `running` is non-empty)
      }
      const auto it = running.find(pid);
      if (it == running.end()) continue;
      g_children[it->second.slot].store(0);
      slot_used[it->second.slot] = false;
      collect(it->second, status);
      running.erase(it);
      write_summary();
    }
    sigaction(SIGINT, &old_int, nullptr);
    sigaction(SIGTERM, &old_term, nullptr);
  }

  int finish() const {
    std::map<std::string, int> counts;
    for (const auto& r : rows_) ++counts[r.status];
    if (!request_.quiet) {
      std::string parts;
      for (const auto& [status, n] : counts)
        parts += fmt::format("{}{} {}", parts.empty() ? "" : ", ", n, status);
      std::cout << fmt::format("sweep: {} run{}: {}; summary in {}", rows_.size(),
                               rows_.size() == 1 ? "" : "s", parts, (out_ / "summary.csv").string())
                << std::endl;
    }
    if (g_signal.load() != 0) {
      std::cerr << "fragdem sweep: interrupted; run `fragdem sweep " << spec_.file << " --out "
                << out_.string() << "` again to resume the interrupted runs and do the rest\n";
      return kExitInterrupted;
    }
    return counts["completed"] == static_cast<int>(rows_.size()) ? kExitAllCompleted : kExitSomeNot;
  }

  const SweepRequest& request_;
  SweepSpec spec_;
  fs::path out_;
  std::string exe_;
  std::vector<SweepRun> runs_;
  std::vector<Row> rows_;
  std::set<std::size_t> resume_;
  std::vector<std::string> identity_;  // io::scenario_identity of each run's scenario
  int lock_fd_ = -1;                   // DIR/sweep.lock, held (flock) while the sweep works
  std::size_t to_run_ = 0, finished_ = 0;
};

}  // namespace

int run_sweep(const SweepRequest& request) {
  SweepSpec spec;
  try {
    spec = read_sweep_spec(request.scenario_file);
  } catch (const ScenarioError& e) {
    std::cerr << e.what();
    return kExitBadInput;
  }
  try {
    Sweep sweep(request, std::move(spec));
    return sweep.run();
  } catch (const std::exception& e) {
    std::cerr << "fragdem sweep: " << e.what() << "\n";
    return kExitSomeNot;
  }
}

}  // namespace fragdem::run
