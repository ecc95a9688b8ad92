#include "app/frame_times.h"

#include <gtest/gtest.h>

#include <sstream>
#include <stdexcept>

#include "tests/sim/temp_dir.h"

namespace farlab::app {
namespace {

using namespace std::chrono_literals;
using Clock = FrameTimes::Clock;

TEST(FrameTimes, TheWorstIsOfTheLastTwoSeconds) {
  FrameTimes times;
  EXPECT_EQ(times.worst_recent(), 0);
  const Clock::time_point t0{};
  times.record(0.080, t0, "idle");
  times.record(0.010, t0 + 1s, "idle");
  EXPECT_EQ(times.worst_recent(), 0.080);
  times.record(0.020, t0 + 2s, "idle");
  EXPECT_EQ(times.worst_recent(), 0.080) << "two seconds old: still in";
  times.record(0.015, t0 + 2s + 1ms, "idle");
  EXPECT_EQ(times.worst_recent(), 0.020);
}

TEST(FrameTimes, LogsEveryFrameWithTheTrainingState) {
  const farlab::testing::TempDir dir("farlab-frame-times");
  const std::filesystem::path path = dir.path() / "frames.csv";
  {
    FrameTimes times;
    times.log_to(path);
    const Clock::time_point now = Clock::now();
    times.record(0.0125, now, "training");
    times.record(0.002, now, "finished");
  }
  std::istringstream lines(farlab::testing::read_text(path));
  std::string header, first, second, more;
  std::getline(lines, header);
  std::getline(lines, first);
  std::getline(lines, second);
  EXPECT_EQ(header, "seconds,frame_ms,training");
  EXPECT_EQ(first.substr(first.find(',')), ",12.500,training") << first;
  EXPECT_EQ(second.substr(second.find(',')), ",2.000,finished") << second;
  EXPECT_FALSE(std::getline(lines, more));
}

TEST(FrameTimes, AnUnwritableLogIsAnError) {
  FrameTimes times;
  EXPECT_THROW(times.log_to("/no/such/folder/frames.csv"), std::runtime_error);
}

}  // namespace
}  // namespace farlab::app
