#include "sim/atomic_write.h"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <random>
#include <string>
#include <thread>

#include "tests/sim/temp_dir.h"

namespace farlab {
namespace {

// Large enough that a write and its fsync take a while: a kill lands mid-write.
constexpr std::size_t kBytes = std::size_t{4} << 20;

// Version `n` of the file: one letter throughout, so that any mix or cut is seen.
std::string version(int n) { return std::string(kBytes, static_cast<char>('a' + n % 26)); }

bool is_a_version(const std::string& contents) {
  return contents.size() == kBytes && contents.find_first_not_of(contents.front()) == std::string::npos;
}

// What the window's saves (scenario, trajectory, settings, planner) rely on: a process killed
// with SIGKILL while it saves leaves the old file or the whole new one, never a part of either.
TEST(AtomicWrite, AWriterKilledAtRandomMomentsLeavesAWholeFile) {
  const testing::TempDir dir("farlab-atomic-write");
  const auto file = dir.path() / "scenario.json";
  write_file_atomically(file, version(0));
  std::mt19937 random(17);  // the moments are seeded: the same on every run
  // Where fsync is cheap (tmpfs) a kill often falls between two writes, so rounds go on until
  // enough of them landed mid-write; every round must still leave a whole file.
  int killed_mid_write = 0;
  for (int round = 0; round < 200 && killed_mid_write < 4; ++round) {
    int started[2];
    ASSERT_EQ(::pipe(started), 0);
    const pid_t pid = ::fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      ::close(started[0]);
      // Both versions are made before the start is signalled: the child's time goes to writing.
      const std::string versions[2] = {version(round + 1), version(round + 2)};
      if (::write(started[1], "", 1) != 1) ::_exit(1);
      for (int n = 0; n < 100000; ++n) write_file_atomically(file, versions[n % 2]);
      ::_exit(0);
    }
    // The moment counts from the writer's start, not from fork(), which a loaded machine can delay.
    ::close(started[1]);
    char byte;
    ASSERT_EQ(::read(started[0], &byte, 1), 1);
    ::close(started[0]);
    std::this_thread::sleep_for(std::chrono::milliseconds(std::uniform_int_distribution(1, 40)(random)));
    ASSERT_EQ(::kill(pid, SIGKILL), 0);
    int status = 0;
    ASSERT_EQ(::waitpid(pid, &status, 0), pid);
    ASSERT_TRUE(WIFSIGNALED(status)) << "the writer ended before the kill";
    EXPECT_TRUE(is_a_version(testing::read_text(file))) << "round " << round << ": a part of a file";
    // A killed writer cannot remove its temporary: it stays beside the file, under another name.
    for (const std::string& name : dir.names()) {
      if (name == file.filename()) continue;
      EXPECT_TRUE(name.starts_with(".scenario.json." + std::to_string(pid) + "-") && name.ends_with(".tmp")) << name;
      std::filesystem::remove(dir.path() / name);
      ++killed_mid_write;
    }
  }
  // Otherwise every kill fell between two writes and the test showed nothing.
  ASSERT_GE(killed_mid_write, 4);
}

}  // namespace
}  // namespace farlab
