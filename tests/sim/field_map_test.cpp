#include <gtest/gtest.h>

#include <string>

#include "sim/field_map.h"
#include "sim/file_error.h"
#include "sim/map_pixels.h"
#include "sim/map_text.h"

namespace farlab {
namespace {

// An irregular 7x5 field: every kind of cell, no-fly cells cutting off the right and the bottom.
constexpr const char* kValley =
    "B..P.XX\n"
    ".F#..XX\n"
    ".P...PX\n"
    "..#F..X\n"
    "XX.P..X\n";

Scenario read_text(const std::string& text) {
  return map_scenario(parse_map_text(text, "m.txt"), MapFormat::Text, "m.txt", "m");
}

// The one-line message a bad map gets.
std::string text_error(const std::string& text) {
  try {
    read_text(text);
  } catch (const FileError& e) {
    return e.what();
  }
  return "accepted";
}

TEST(TextMap, ReadsEveryKindInRowMajorOrder) {
  const Scenario s = read_text(kValley);
  EXPECT_EQ(s.name, "m");
  EXPECT_EQ(s.width, 7);
  EXPECT_EQ(s.height, 5);
  EXPECT_EQ(s.base, (Cell{0, 0}));
  EXPECT_EQ(s.fires, (std::vector<Cell>{{1, 1}, {3, 3}}));
  EXPECT_EQ(s.obstacles, (std::vector<Cell>{{2, 1}, {2, 3}}));
  EXPECT_EQ(s.pois, (std::vector<Cell>{{3, 0}, {1, 2}, {5, 2}, {3, 4}}));
  EXPECT_EQ(s.no_fly, (std::vector<Cell>{{5, 0}, {6, 0}, {5, 1}, {6, 1}, {6, 2}, {6, 3}, {0, 4}, {1, 4}, {6, 4}}));
  EXPECT_EQ(find_scenario_problem(s), std::nullopt);
}

TEST(TextMap, ImportThenExportGivesTheSameMap) { EXPECT_EQ(map_text(scenario_map(read_text(kValley))), kValley); }

TEST(TextMap, ReadsWindowsLineBreaksAndNoFinalBreak) {
  EXPECT_EQ(read_text("B.\r\n.P\r\n"), read_text("B.\n.P\n"));
  EXPECT_EQ(read_text("B.\n.P"), read_text("B.\n.P\n"));
}

TEST(TextMap, RejectsBadMapsNamingTheLineAndColumn) {
  EXPECT_EQ(text_error("...\n.P.\n"), "m.txt: the map has no base (B)");
  EXPECT_EQ(text_error("B..\n..B\n"), "m.txt: line 2, column 3: a second base (the first is at line 1, column 1)");
  EXPECT_EQ(text_error("B..\n.Q.\n"), "m.txt: line 2, column 2: unknown character 'Q' (a cell is one of . F # P B X)");
  EXPECT_EQ(text_error("B..\n. .\n"), "m.txt: line 2, column 2: unknown character ' ' (a cell is one of . F # P B X)");
  EXPECT_EQ(text_error("B..\n.\t.\n"),
            "m.txt: line 2, column 2: unknown character byte 0x09 (a cell is one of . F # P B X)");
  EXPECT_EQ(text_error("B..\n....\n"), "m.txt: line 2: has 4 cells, line 1 has 3");
  EXPECT_EQ(text_error("B..\n\n...\n"), "m.txt: line 2: has 0 cells, line 1 has 3");
  EXPECT_EQ(text_error(""), "m.txt: file is empty");
  EXPECT_EQ(text_error("\n"), "m.txt: file is empty");
  EXPECT_EQ(text_error("B.P.\n"), "m.txt: the map has 1 row, a field has 2..64");
  EXPECT_EQ(text_error("B\n.\n"), "m.txt: the map has 1 column, a field has 2..64");
}

TEST(TextMap, RejectsMapsOver64By64) {
  const std::string row64(64, '.');
  std::string tall = "B" + row64.substr(1) + "\n";
  for (int y = 1; y < 64; ++y) tall += row64 + "\n";
  EXPECT_EQ(read_text(tall).height, 64);
  EXPECT_EQ(text_error(tall + row64 + "\n"), "m.txt: line 65: the map has more than 64 lines");
  EXPECT_EQ(text_error("B" + row64 + "\n" + row64 + ".\n"),
            "m.txt: line 1, column 65: the line is longer than 64 cells");
}

TEST(TextMap, RejectsMorePoisThanSupported) {
  std::string text = "B" + std::string(63, '.') + "\n";
  for (int y = 1; y < 6; ++y) text += std::string(64, 'P') + "\n";  // 320 PoIs
  EXPECT_EQ(text_error(text), "m.txt: line 6, column 1: PoI number 257, more than the 256 supported");
}

// RGBA pixels of a 2x2 map.
std::vector<std::uint8_t> pixels(std::initializer_list<std::uint32_t> rgb, std::uint8_t alpha = 255) {
  std::vector<std::uint8_t> out;
  for (std::uint32_t c : rgb)
    out.insert(out.end(), {static_cast<std::uint8_t>(c >> 16), static_cast<std::uint8_t>(c >> 8),
                           static_cast<std::uint8_t>(c), alpha});
  return out;
}

std::string pixel_error(int width, int height, const std::vector<std::uint8_t>& rgba) {
  try {
    map_scenario(map_of_pixels(width, height, rgba, "m.png"), MapFormat::Png, "m.png", "m");
  } catch (const FileError& e) {
    return e.what();
  }
  return "accepted";
}

TEST(PixelMap, ColoursOfSpecSection8) {
  const FieldMap map = map_of_pixels(3, 2, pixels({0xFFFFFF, 0xFF0000, 0x000000, 0x0000FF, 0x00FF00, 0x808080}), "m");
  EXPECT_EQ(map.cells, (std::vector<MapCell>{MapCell::Free, MapCell::Fire, MapCell::Obstacle, MapCell::Poi,
                                             MapCell::Base, MapCell::NoFly}));
  EXPECT_EQ(map_pixels(map), pixels({0xFFFFFF, 0xFF0000, 0x000000, 0x0000FF, 0x00FF00, 0x808080}));
}

TEST(PixelMap, RejectsBadPixelsNamingTheRowAndColumn) {
  EXPECT_EQ(pixel_error(2, 2, pixels({0x00FF00, 0xFFFFFF, 0xFFFFFF, 0x7F7F7F})),
            "m.png: pixel row 1, column 1: unknown colour RGB 127 127 127 (a cell is white, red, black, blue, "
            "green or grey 128 128 128)");
  EXPECT_EQ(pixel_error(2, 2, pixels({0x00FF00, 0xFFFFFF, 0x00FF00, 0xFFFFFF})),
            "m.png: pixel row 1, column 0: a second base (the first is at pixel row 0, column 0)");
  EXPECT_EQ(pixel_error(2, 2, pixels({0xFFFFFF, 0xFFFFFF, 0xFFFFFF, 0xFFFFFF})),
            "m.png: the map has no base (a green pixel, RGB 0 255 0)");
  EXPECT_EQ(pixel_error(2, 2, pixels({0x00FF00, 0xFFFFFF, 0xFFFFFF, 0xFFFFFF}, 0)),
            "m.png: pixel row 0, column 0: is not opaque (alpha 0); a map's pixels are");
  EXPECT_EQ(pixel_error(65, 1, std::vector<std::uint8_t>(65 * 4, 255)),
            "m.png: the image is 65 x 1 pixels, a map has at most 64 x 64 (one pixel a cell)");
}

}  // namespace
}  // namespace farlab
