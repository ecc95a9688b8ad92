#pragma once

#include <gtest/gtest.h>
#include <stb_image.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "planners/oracle/oracle_planner.h"
#include "render/image.h"
#include "sim/trajectory.h"
#include "tests/headless/run_program.h"
#include "tests/planners/builtin_values.h"

namespace farlab::testing {

namespace fs = std::filesystem;

// A folder of its own for each test, removed after it.
class TempFolderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("farlab-render-" + std::to_string(::getpid()) + "-" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  // FARLAB_KEEP_TEST_FILES=1 keeps the pictures to look at.
  void TearDown() override {
    if (!std::getenv("FARLAB_KEEP_TEST_FILES")) fs::remove_all(dir_);
  }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }

  fs::path dir_;
};

// A 6x5 field: base (0, 0), fire (3, 1), obstacle (5, 4); PoIs HR (3, 2), MR (1, 1), LR (0, 4).
inline Scenario small_scenario() {
  Scenario s;
  s.name = "pixels";
  s.width = 6;
  s.height = 5;
  s.fires = {{3, 1}};
  s.obstacles = {{5, 4}};
  s.pois = {{3, 2}, {1, 1}, {0, 4}};
  return s;
}

// East along the top row into the fire (a collision), back, down the left column to the LR PoI,
// back up and land: 16 steps.
inline std::vector<Action> small_flight() {
  using A = Action;
  return {A::East,  A::East,  A::East,  A::South, A::West,  A::West,  A::West,  A::South,
          A::South, A::South, A::South, A::North, A::North, A::North, A::North, A::Land};
}

// A PNG read back with stb_image, as RGBA; width 0 if it cannot be read.
inline render::Image load_png(const std::string& path) {
  render::Image image;
  int w = 0, h = 0, channels = 0;
  std::unique_ptr<unsigned char, void (*)(void*)> data(stbi_load(path.c_str(), &w, &h, &channels, 4), stbi_image_free);
  if (!data) return image;
  image.width = w;
  image.height = h;
  image.rgba.assign(data.get(), data.get() + static_cast<std::size_t>(w) * h * 4);
  return image;
}

// Whether two colours are within `tolerance` on every channel.
inline bool near_color(std::uint32_t a, std::uint32_t b, int tolerance = 2) {
  for (int shift = 0; shift <= 16; shift += 8) {
    const int ca = static_cast<int>((a >> shift) & 0xFF), cb = static_cast<int>((b >> shift) & 0xFF);
    if (std::abs(ca - cb) > tolerance) return false;
  }
  return true;
}

// The oracle's greedy flight on a scenario.
inline std::vector<Action> oracle_actions(const Scenario& scenario) {
  OraclePlanner planner(std::make_shared<const Field>(scenario), values_of("oracle", "best"), 1);
  planner.train({}, {}, {});
  return greedy_actions(planner);
}

// The frames ffprobe counts in a video's first stream, or -1 without ffprobe.
inline int count_frames(const std::string& video, const std::string& err_file) {
  if (std::system("command -v ffprobe >/dev/null 2>&1") != 0) return -1;
  const ProgramResult r = run_command(
      "ffprobe -v error -count_frames -select_streams v:0 -show_entries stream=nb_read_frames "
      "-of default=noprint_wrappers=1:nokey=1 '" +
          video + "'",
      err_file);
  return r.status == 0 ? std::atoi(r.out.c_str()) : -2;
}

}  // namespace farlab::testing
