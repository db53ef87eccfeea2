// The progress reporter off a terminal (a batch job's log): one line per update at its
// interval, the fraction never backwards, the ETA from the recent rate.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>
#include <thread>

#include "fragdem/io/progress.hpp"

namespace {

std::string read_all(std::FILE* f) {
  std::rewind(f);
  std::string text;
  char buf[512];
  while (std::fgets(buf, sizeof buf, f)) text += buf;
  return text;
}

}  // namespace

TEST(Progress, OffATerminalEachUpdateIsALineAndTheFractionNeverGoesBack) {
  std::FILE* f = std::tmpfile();
  ASSERT_NE(f, nullptr);
  {
    fragdem::io::ProgressReporter p(false, f, 0.0);  // a line at every update
    p.begin_stage("deposit");
    p.update(0.50, 10, 10, "unbalanced 1e-3");
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    p.update(0.30, 20, 20);  // the ratio bounced back up
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    p.update(0.60, 30, 30);
    p.end_stage();
  }
  const std::string text = read_all(f);
  std::fclose(f);
  EXPECT_NE(text.find("deposit [##########----------]  50.0%  step 10"), std::string::npos) << text;
  EXPECT_EQ(text.find(" 30.0%"), std::string::npos) << text;
  EXPECT_NE(text.find("step 20"), std::string::npos) << text;  // shown at 50 % still
  EXPECT_NE(text.find(" 60.0%  step 30"), std::string::npos) << text;
  EXPECT_NE(text.find("ETA 0:00:"), std::string::npos) << text;  // 0.1 in 20 ms: 0.4 in ~0.1 s
  EXPECT_NE(text.find("unbalanced 1e-3"), std::string::npos) << text;
  EXPECT_NE(text.find("stage deposit: 30 steps"), std::string::npos) << text;
}
