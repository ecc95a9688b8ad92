#include "render/map_file.h"

#include <gtest/gtest.h>

#include "render/png_file.h"
#include "sim/file_error.h"
#include "sim/json_reader.h"
#include "sim/map_text.h"
#include "tests/render/render_test_support.h"
#include "tests/sim/temp_dir.h"

namespace farlab {
namespace {

using namespace render;

class MapFile : public testing::TempFolderTest {};

constexpr const char* kRiver =
    "B...XX..\n"
    ".P..XX.P\n"
    "..F.XX..\n"
    "#...XX.#\n"
    "........\n"
    ".P..XX..\n";

TEST_F(MapFile, CorruptedImageDataIsOneLineNamingTheFile) {
  // Bytes changed inside a map's image data, on a path where stb gives no reason (it once
  // became "string pointer is null" and exit status 1).
  const std::string bytes = read_file_bytes(FARLAB_FUZZ_REGRESSIONS "/map_png/null-failure-reason.png");
  try {
    decode_map_png(bytes, "river.png");
    FAIL() << "a corrupted PNG decoded";
  } catch (const FileError& e) {
    EXPECT_STREQ(e.what(), "river.png: not a PNG image (its image data does not decode)");
  }
}

TEST_F(MapFile, AChunkDeclaredPastTheEndIsRefusedBeforeStbAllocatesForIt) {
  // A fuzz finding: a second IDAT chunk declaring a gigabyte made stb reallocate 2 GiB.
  const std::string bytes = read_file_bytes(FARLAB_FUZZ_REGRESSIONS "/map_png/chunk-past-the-end.png");
  try {
    decode_map_png(bytes, "river.png");
    FAIL() << "a PNG whose chunk runs past its end decoded";
  } catch (const FileError& e) {
    EXPECT_STREQ(
        e.what(),
        "river.png: not a PNG image (the chunk at byte 154 declares 1073741933 bytes, past the end of the file)");
  }
}

TEST_F(MapFile, AHeaderTooLargeForAMapIsRefusedBeforeDecoding) {
  // The header of a 20000 x 20000 image and nothing else: stb would allocate for its pixels.
  std::string bytes("\x89PNG\r\n\x1a\n\0\0\0\x0dIHDR\0\0\x4e\x20\0\0\x4e\x20\x08\x02\0\0\0\0\0\0\0", 33);
  try {
    decode_map_png(bytes, "huge.png");
    FAIL() << "a 20000 x 20000 header decoded";
  } catch (const FileError& e) {
    EXPECT_STREQ(e.what(), "huge.png: the image is 20000 x 20000 pixels, a map has at most 64 x 64 (one pixel a cell)");
  }
}

TEST_F(MapFile, PngImportThenExportGivesTheSameImage) {
  const Scenario river = map_scenario(parse_map_text(kRiver, "river.txt"), MapFormat::Text, "river.txt", "river");
  write_map_file(path("river.png"), river);
  const Image image = testing::load_png(path("river.png"));
  ASSERT_EQ(image.width, 8);
  ASSERT_EQ(image.height, 6);
  EXPECT_EQ(image.rgb(0, 0), 0x00FF00u);
  EXPECT_EQ(image.rgb(4, 0), 0x808080u);
  EXPECT_EQ(image.rgb(2, 2), 0xFF0000u);
  EXPECT_EQ(image.rgb(0, 3), 0x000000u);
  EXPECT_EQ(image.rgb(1, 1), 0x0000FFu);

  const Scenario back = read_map_file(path("river.png"));
  EXPECT_EQ(back.name, "river");
  EXPECT_EQ(back, river);
  write_map_file(path("again.png"), back);
  EXPECT_EQ(read_file_bytes(path("again.png")), read_file_bytes(path("river.png")));
  write_map_file(path("river.txt"), back);
  EXPECT_EQ(read_file_bytes(path("river.txt")), kRiver);
}

TEST_F(MapFile, RejectsBadPngsNamingThePixel) {
  Image image{3, 2, std::vector<std::uint8_t>(3 * 2 * 4, 255)};
  image.rgba[1] = 0;  // (0, 0) magenta-ish: 255 0 255
  write_png_file(path("bad.png"), image);
  try {
    read_map_file(path("bad.png"));
    FAIL() << "accepted";
  } catch (const FileError& e) {
    EXPECT_EQ(e.field, "pixel row 0, column 0");
    EXPECT_EQ(e.problem.substr(0, 30), "unknown colour RGB 255 0 255 (");
  }
  testing::write_text(path("text.png"), "B.\n.P\n");
  EXPECT_THROW(read_map_file(path("text.png")), FileError);
  EXPECT_THROW(read_map_file(path("map.bmp")), std::invalid_argument);
}

}  // namespace
}  // namespace farlab
