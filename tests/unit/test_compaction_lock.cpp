// The genesis cache's lock (lab/compaction_cache.hpp): a second run of the same box waits until
// the first releases it, a run of another box does not wait, and a stop request ends the wait.
// The holders are threads with their own open file, which flock(2) treats as two processes.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <optional>
#include <thread>

#include "fragdem/core/stop_request.hpp"
#include "fragdem/lab/compaction_cache.hpp"

namespace fs = std::filesystem;

namespace fragdem::lab {
namespace {

CompactionSpec box(unsigned seed) {
  CompactionSpec s;
  s.box_hi = Vec3(0.02, 0.02, 0.02);
  s.r_min = 1e-3;
  s.seed = seed;
  return s;
}

fs::path fresh_dir(const char* name) {
  const fs::path dir = fs::temp_directory_path() / name;
  fs::remove_all(dir);
  return dir;
}

// Waits up to 5 s for `flag`: a thread that should get through is given ample time.
bool becomes_true(const std::atomic<bool>& flag) {
  for (int i = 0; i < 500 && !flag; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  return flag;
}

TEST(CompactionLock, ASecondRunOfTheSameBoxWaitsForTheFirst) {
  const fs::path dir = fresh_dir("fragdem_test_compaction_lock_same");
  std::optional<CompactionLock> first(std::in_place, dir.string(), box(1));
  EXPECT_FALSE(first->waited());
  std::atomic<bool> second_holds{false};
  bool second_waited = false;
  std::thread second([&] {
    CompactionLock lock(dir.string(), box(1));
    second_waited = lock.waited();
    second_holds = true;
  });
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  EXPECT_FALSE(second_holds) << "the second run took the lock while the first held it";
  first.reset();
  EXPECT_TRUE(becomes_true(second_holds)) << "the second run did not get the lock once it was free";
  second.join();
  EXPECT_TRUE(second_waited);
  fs::remove_all(dir);
}

TEST(CompactionLock, ARunOfAnotherBoxDoesNotWait) {
  const fs::path dir = fresh_dir("fragdem_test_compaction_lock_other");
  CompactionLock first(dir.string(), box(1));
  std::atomic<bool> other_holds{false};
  bool other_waited = true;
  std::thread other([&] {
    CompactionLock lock(dir.string(), box(2));  // another seed: another packing
    other_waited = lock.waited();
    other_holds = true;
  });
  const bool got = becomes_true(other_holds);
  if (!got) g_stop_requested = 1;  // free the thread so that the test can end
  other.join();
  g_stop_requested = 0;
  EXPECT_TRUE(got) << "a run of another box waited";
  EXPECT_FALSE(other_waited);
  fs::remove_all(dir);
}

TEST(CompactionLock, AStopRequestEndsTheWait) {
  const fs::path dir = fresh_dir("fragdem_test_compaction_lock_stop");
  CompactionLock first(dir.string(), box(1));
  std::atomic<bool> stopped{false};
  std::thread second([&] {
    try {
      CompactionLock lock(dir.string(), box(1));
    } catch (const StopRequested&) {
      stopped = true;
    }
  });
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  g_stop_requested = 1;
  const bool got = becomes_true(stopped);
  second.join();  // with the stop flag set the thread ends either way
  g_stop_requested = 0;
  EXPECT_TRUE(got) << "the waiting run did not stop on the request";
  fs::remove_all(dir);
}

}  // namespace
}  // namespace fragdem::lab
