// No result is ever lost: a run never replaces an earlier one unless told to, --overwrite
// removes only what fragdem wrote, a SIGKILL loses at most the time since the last checkpoint
// (and resuming then gives the uninterrupted run's outputs, bit for bit), a checkpoint edited
// by hand is refused, and `resume --set` changes a run from its checkpoint on, on the record.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <thread>

#include "fragdem/run/run_driver.hpp"
#include "support/bead_box.hpp"
#include "support/cli.hpp"
#include "support/glass_material.hpp"
#include "support/read_csv.hpp"
#include "support/slurp.hpp"
#include "support/temp_dir.hpp"

namespace fs = std::filesystem;
using fragdem::test_support::bead_box_scenario;
using fragdem::test_support::run_cli;
using fragdem::test_support::slurp;
using namespace fragdem;

namespace {

fs::path fresh_dir(const std::string& name) {
  return fragdem::test_support::fresh_temp_dir("run_safety_" + name);
}

fs::path write(const fs::path& file, const std::string& text) {
  fs::create_directories(file.parent_path());
  std::ofstream(file) << text;
  return file;
}

nlohmann::json run_json(const fs::path& dir) {
  return nlohmann::json::parse(slurp(dir / "run.json"));
}

// One glass sphere thrown at the floor at 5 km/s from 1 % of its radius above it: its overlap
// passes half its radius within the first steps, an instability no check can see before.
std::string thrown_sphere() {
  return std::string(fragdem::test_support::kGlassMaterial) + R"([[particle]]
material = "glass"
radius = "1 cm"
position = "0 0 1.01 cm"
velocity = "0 0 -5000 m/s"
[[wall]]
name = "floor"
shape = "plane"
point = [0, 0, 0]
normal = [0, 0, 1]
material = "glass"
[[stage]]
name = "go"
until = { steps = 100 }
)";
}

std::string quiet_run(const fs::path& file, const fs::path& out, const std::string& more = "") {
  return "run " + file.string() + " --out " + out.string() + " --quiet --threads 1 " + more;
}

}  // namespace

TEST(RunDirectory, ARunIntoAFolderThatHoldsARunIsRefusedAndTheEarlierRunKept) {
  const fs::path d = fresh_dir("refuse");
  const fs::path box = write(d / "box.toml", bead_box_scenario(200));
  ASSERT_EQ(run_cli(quiet_run(box, d / "out"), d).code, 0);
  const std::string history = slurp(d / "out" / "history.csv");
  ASSERT_GT(history.size(), 1000u);

  // The second run would fail at its first steps: it is not even started.
  const fs::path bad = write(d / "thrown.toml", thrown_sphere());
  const auto r = run_cli(quiet_run(bad, d / "out"), d);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("fragdem resume"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("--overwrite"), std::string::npos) << r.err;
  EXPECT_EQ(slurp(d / "out" / "history.csv"), history);
  EXPECT_EQ(run_json(d / "out")["status"], "completed");
}

TEST(RunDirectory, AFailureAtTheFirstStepsLeavesFailedWithItsCause) {
  const fs::path d = fresh_dir("fail");
  const fs::path bad = write(d / "thrown.toml", thrown_sphere());
  const auto r = run_cli(quiet_run(bad, d / "out"), d);
  EXPECT_EQ(r.code, 1) << r.err;
  const auto j = run_json(d / "out");
  EXPECT_EQ(j["status"], "failed");
  ASSERT_TRUE(j.contains("message"));
  EXPECT_FALSE(j["message"].get<std::string>().empty());
  EXPECT_LT(j["steps"].get<long long>(), 100);
  EXPECT_TRUE(j.contains("finished_at"));
}

TEST(RunDirectory, OverwriteRemovesOnlyTheFilesFragdemWrote) {
  const fs::path d = fresh_dir("overwrite");
  // Snapshots every 100 steps: the first run leaves 18, the second (shorter) 5.
  const fs::path longer = write(d / "long.toml", bead_box_scenario(300, "snapshot_every = 100\n"));
  ASSERT_EQ(run_cli(quiet_run(longer, d / "out"), d).code, 0);
  ASSERT_TRUE(fs::exists(d / "out" / "snapshots" / "particles_000018.vtu"));
  write(d / "out" / "notes.txt", "my notes\n");
  write(d / "out" / "snapshots" / "my_view.pvsm", "a ParaView state of mine\n");
  write(d / "out" / "psd" / "sieve_test.csv", "measured\n");

  const fs::path shorter = write(d / "short.toml", bead_box_scenario(1, "snapshot_every = 500\n"));
  const auto r = run_cli(quiet_run(shorter, d / "out", "--overwrite"), d);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(slurp(d / "out" / "notes.txt"), "my notes\n");
  EXPECT_TRUE(fs::exists(d / "out" / "snapshots" / "my_view.pvsm"));
  EXPECT_TRUE(fs::exists(d / "out" / "psd" / "sieve_test.csv"));
  EXPECT_FALSE(fs::exists(d / "out" / "snapshots" / "particles_000018.vtu"))
      << "the earlier run's file stayed";
  EXPECT_TRUE(fs::exists(d / "out" / "snapshots" / "particles_000003.vtu"));
  EXPECT_EQ(run_json(d / "out")["steps"], 1501);
}

TEST(RunDirectory, RunOnAnInterruptedFolderRefusesAndResumeGoesOn) {
  const fs::path d = fresh_dir("interrupted");
  const fs::path box = write(d / "box.toml", bead_box_scenario(500));
  run::request_interrupt_at_step(900);
  ASSERT_EQ(run::run_scenario({.scenario_file = box.string(),
                               .out_dir = (d / "out").string(),
                               .threads = 1,
                               .quiet = true}),
            run::kExitInterrupted);
  run::request_interrupt_at_step(-1);
  const std::string state = slurp(d / "out" / "checkpoint" / "state.bin");
  ASSERT_FALSE(state.empty());

  const auto r = run_cli(quiet_run(box, d / "out"), d);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("interrupted"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("fragdem resume"), std::string::npos) << r.err;
  EXPECT_EQ(slurp(d / "out" / "checkpoint" / "state.bin"), state)
      << "the refused run touched the checkpoint";

  const auto resumed = run_cli("resume " + (d / "out").string() + " --quiet", d);
  ASSERT_EQ(resumed.code, 0) << resumed.err;
  const auto j = run_json(d / "out");
  EXPECT_EQ(j["status"], "completed");
  EXPECT_EQ(j["steps"], 2000);
  // Provenance: one segment per process, the first one's command, UTC times.
  ASSERT_EQ(j["segments"].size(), 2u);
  EXPECT_EQ(j["segments"][0]["status"], "interrupted");
  EXPECT_EQ(j["segments"][0]["last_step"], 900);
  EXPECT_EQ(j["segments"][1]["first_step"], 900);
  EXPECT_NE(j["segments"][1]["command"].get<std::string>().find("resume"), std::string::npos);
  EXPECT_EQ(j["started_at"].get<std::string>().size(), 20u);  // 2026-12-25T07:26:47Z
  EXPECT_EQ(j["started_at"].get<std::string>().back(), 'Z');
  EXPECT_FALSE(j["commit"].get<std::string>().empty());
  EXPECT_FALSE(j["host"].get<std::string>().empty());
  // A completed run keeps no checkpoint, and a resume says there is nothing to do.
  EXPECT_FALSE(fs::exists(d / "out" / "checkpoint"));
  const auto again = run_cli("resume " + (d / "out").string() + " --quiet", d);
  EXPECT_EQ(again.code, 2);
  EXPECT_NE(again.err.find("nothing to resume"), std::string::npos) << again.err;
}

// Off a terminal (a batch job's log) each finished stage gets a line with its step count.
TEST(RunDirectory, OffATerminalEachStageEndsWithItsStepCount) {
  const fs::path d = fresh_dir("stage_lines");
  const fs::path box = write(d / "box.toml", bead_box_scenario(500));
  const auto r =
      run_cli("run " + box.string() + " --out " + (d / "out").string() + " --threads 1", d);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("stage fall: 1500 steps"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("stage press: 500 steps"), std::string::npos) << r.err;
}

// A real SIGKILL mid-run (no handler runs): the folder says "running" though nothing runs,
// `fragdem info` calls it stale, and the resume from the last periodic checkpoint writes the
// very history and break-free outputs of the run left alone.
TEST(RunDirectory, KillNineThenResumeIsBitIdentical) {
  const fs::path d = fresh_dir("kill9");
  const fs::path box =
      write(d / "box.toml", bead_box_scenario(120000, "checkpoint_interval = \"0.2 s\"\n"));
  ASSERT_EQ(run_cli(quiet_run(box, d / "whole"), d).code, 0);

  const fs::path out = d / "killed";
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    std::freopen("/dev/null", "w", stdout);
    std::freopen("/dev/null", "w", stderr);
    execl(FRAGDEM_BINARY, FRAGDEM_BINARY, "run", box.c_str(), "--out", out.c_str(), "--quiet",
          "--threads", "1", static_cast<char*>(nullptr));
    _exit(127);
  }
  // Killed once its first periodic checkpoint is complete.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (!fs::exists(out / "checkpoint" / "meta.json") &&
         std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  ASSERT_EQ(kill(pid, SIGKILL), 0);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the run ended before it was killed: make it longer";
  EXPECT_EQ(run_json(out)["status"], "running");

  const auto info = run_cli("info " + out.string(), d);
  EXPECT_EQ(info.code, 0);
  EXPECT_NE(info.out.find("stale"), std::string::npos) << info.out;

  const auto resumed = run_cli("resume " + out.string() + " --quiet", d);
  ASSERT_EQ(resumed.code, 0) << resumed.err;
  EXPECT_EQ(slurp(out / "history.csv"), slurp(d / "whole" / "history.csv"));
  const auto j = run_json(out);
  EXPECT_EQ(j["status"], "completed");
  EXPECT_EQ(j["steps"], 121500);
  ASSERT_EQ(j["segments"].size(), 2u);
  EXPECT_EQ(j["segments"][0]["status"], "killed (no end recorded)");
}

TEST(RunDirectory, ACheckpointWhoseScenarioWasEditedIsRefused) {
  const fs::path d = fresh_dir("edited");
  const fs::path box = write(d / "box.toml", bead_box_scenario(500));
  run::request_interrupt_at_step(900);
  ASSERT_EQ(run::run_scenario({.scenario_file = box.string(),
                               .out_dir = (d / "out").string(),
                               .threads = 1,
                               .quiet = true}),
            run::kExitInterrupted);
  run::request_interrupt_at_step(-1);
  const fs::path saved = d / "out" / "checkpoint" / "scenario.toml";
  std::string text = slurp(saved);
  const auto at = text.find("friction = 0.4");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, 14, "friction = 0.1");
  write(saved, text);
  const auto r = run_cli("resume " + (d / "out").string() + " --quiet", d);
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.err.find("--set"), std::string::npos) << r.err;
  EXPECT_EQ(run_json(d / "out")["status"], "interrupted");
}

TEST(RunDirectory, ResumeSetChangesTheRunFromTheCheckpointOnAndRecordsIt) {
  const fs::path d = fresh_dir("resume_set");
  const fs::path box = write(d / "box.toml", bead_box_scenario(500));
  ASSERT_EQ(run_cli(quiet_run(box, d / "whole"), d).code, 0);
  run::request_interrupt_at_step(1600);
  ASSERT_EQ(run::run_scenario({.scenario_file = box.string(),
                               .out_dir = (d / "out").string(),
                               .threads = 1,
                               .quiet = true}),
            run::kExitInterrupted);
  run::request_interrupt_at_step(-1);

  // A key that the checkpoint's state overrides is refused, and nothing changes.
  const auto refused =
      run_cli("resume " + (d / "out").string() + " --quiet --set generate[0].radius=\"2 mm\"", d);
  EXPECT_EQ(refused.code, 2);
  EXPECT_NE(refused.err.find("cannot change on resume"), std::string::npos) << refused.err;

  const auto r =
      run_cli("resume " + (d / "out").string() + " --quiet --set material[0].friction=0.05", d);
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = run_json(d / "out");
  ASSERT_EQ(j["changes"].size(), 1u);
  EXPECT_EQ(j["changes"][0]["step"], 1600);
  EXPECT_EQ(j["changes"][0]["key"], "material[0].friction");
  EXPECT_EQ(j["changes"][0]["old"], "0.4");
  EXPECT_EQ(j["changes"][0]["new"], "0.05");

  // The same rows up to the checkpoint, other ones after it: the change took effect there.
  auto whole = fragdem::test_support::read_csv(d / "whole" / "history.csv");
  auto changed = fragdem::test_support::read_csv(d / "out" / "history.csv");
  const auto& steps = whole["step"];
  ASSERT_EQ(steps.size(), changed["step"].size());
  const auto& w = whole["friction_dissipated"];
  const auto& c = changed["friction_dissipated"];
  ASSERT_EQ(w.size(), steps.size());
  for (std::size_t k = 0; k < steps.size() && steps[k] <= 1600; ++k)
    EXPECT_EQ(w[k], c[k]) << "step " << steps[k];
  EXPECT_LT(c.back(), w.back()) << "less friction dissipates less";
}

// A relative generator file is resolved once, against the scenario's folder, whether the
// scenario is named from its own folder or from another.
TEST(ScenarioPaths, ARelativeGeneratorFileIsResolvedOnce) {
  const fs::path d = fresh_dir("paths");
  write(d / "sub" / "grains.xyzr", "1 0 0 0 0.001\n2 0.0025 0 0 0.001\n");
  write(d / "sub" / "s.toml", std::string(fragdem::test_support::kGlassMaterial) + R"([[generate]]
kind = "file"
material = "glass"
path = "grains.xyzr"
[[stage]]
name = "go"
until = { steps = 5 }
)");
  const auto from_above = run_cli("check sub/s.toml", d, "cd " + d.string() + " &&");
  EXPECT_EQ(from_above.code, 0) << from_above.err;
  EXPECT_NE(from_above.out.find("2 particles"), std::string::npos) << from_above.out;
  const auto from_inside = run_cli("check s.toml", d, "cd " + (d / "sub").string() + " &&");
  EXPECT_EQ(from_inside.code, 0) << from_inside.err;
}

// `run --continue`, for study scripts run again: this scenario's completed run is kept, its
// interrupted one resumed, and a folder of another scenario still refused.
TEST(RunDirectory, ContinueKeepsACompletedRunResumesAnInterruptedOneAndRefusesAnother) {
  const fs::path d = fresh_dir("continue");
  const fs::path box = write(d / "box.toml", bead_box_scenario(200));
  ASSERT_EQ(run_cli(quiet_run(box, d / "done"), d).code, 0);
  const std::string history = slurp(d / "done" / "history.csv");
  const auto kept = run_cli(quiet_run(box, d / "done", "--continue"), d);
  EXPECT_EQ(kept.code, 0) << kept.err;
  EXPECT_NE(kept.err.find("kept"), std::string::npos) << kept.err;
  EXPECT_EQ(slurp(d / "done" / "history.csv"), history);
  EXPECT_EQ(run_json(d / "done")["segments"].size(), 1u);

  run::request_interrupt_at_step(900);
  ASSERT_EQ(run::run_scenario({.scenario_file = box.string(),
                               .out_dir = (d / "split").string(),
                               .threads = 1,
                               .quiet = true}),
            run::kExitInterrupted);
  run::request_interrupt_at_step(-1);
  const auto resumed = run_cli(quiet_run(box, d / "split", "--continue"), d);
  ASSERT_EQ(resumed.code, 0) << resumed.err;
  EXPECT_EQ(slurp(d / "split" / "history.csv"), history);
  EXPECT_EQ(run_json(d / "split")["segments"].size(), 2u);

  const auto other =
      run_cli(quiet_run(box, d / "done", "--continue --set material[0].friction=0.1"), d);
  EXPECT_EQ(other.code, 2) << other.err;
  EXPECT_EQ(slurp(d / "done" / "history.csv"), history);
}
