#include "sim/printable.h"

#include <gtest/gtest.h>

#include <string>

#include "sim/file_error.h"
#include "sim/scenario_file.h"
#include "tests/sim/temp_dir.h"

namespace farlab {
namespace {

TEST(Printable, KeepsValidUtf8Text) {
  EXPECT_EQ(printable("forest8-16-8-4-s3"), "forest8-16-8-4-s3");
  EXPECT_EQ(printable("Forêt – 火 🔥 \\x41"), "Forêt – 火 🔥 \\x41");
  EXPECT_EQ(printable(""), "");
}

TEST(Printable, EscapesControlCharacters) {
  EXPECT_EQ(printable("a\nb\r\tc"), "a\\nb\\r\\tc");
  EXPECT_EQ(printable(std::string("\x00\x01\x1b[31m\x7f", 8)), "\\x00\\x01\\x1b[31m\\x7f");
  // C1 controls: valid UTF-8 (U+0085, U+009B), but a terminal acts on them.
  EXPECT_EQ(printable("\xc2\x85\xc2\x9b"), "\\xc2\\x85\\xc2\\x9b");
  EXPECT_EQ(printable("\xc2\xa0"), "\xc2\xa0");  // U+00A0, the first printable one after them
}

TEST(Printable, EscapesBytesThatAreNotUtf8) {
  EXPECT_EQ(printable("a\xff"), "a\\xff");
  EXPECT_EQ(printable("\x80x"), "\\x80x");                           // a continuation byte alone
  EXPECT_EQ(printable("\xc0\xaf"), "\\xc0\\xaf");                    // overlong '/'
  EXPECT_EQ(printable("\xe0\x80\xaf"), "\\xe0\\x80\\xaf");           // overlong, three bytes
  EXPECT_EQ(printable("\xed\xa0\x80"), "\\xed\\xa0\\x80");           // a UTF-16 surrogate
  EXPECT_EQ(printable("\xf4\x90\x80\x80"), "\\xf4\\x90\\x80\\x80");  // past U+10FFFF
  EXPECT_EQ(printable("\xe2\x82"), "\\xe2\\x82");                    // cut short at the end
  EXPECT_EQ(printable("\xe2\x82x"), "\\xe2\\x82x");                  // cut short before ASCII
  EXPECT_EQ(printable("\xf0\x9f\x94\xa5\xf0\x9f"), "\xf0\x9f\x94\xa5\\xf0\\x9f");
}

TEST(Printable, EscapingTwiceChangesNothing) {
  for (const std::string s : {"a\nb", "\xff\xfe", "\xc2\x85", "ok \xe2\x82"})
    EXPECT_EQ(printable(printable(s)), printable(s)) << s;
}

TEST(Printable, FileErrorMessagesAreOneLineOfValidUtf8) {
  const FileError e("runs/a\nb.csv", "line 3", "steps: not a number: 1\xff\x1b[2J");
  EXPECT_STREQ(e.what(), "runs/a\\nb.csv: line 3: steps: not a number: 1\\xff\\x1b[2J");
  EXPECT_EQ(e.problem, "steps: not a number: 1\xff\x1b[2J");  // the parts stay as given
}

TEST(Printable, AScenarioThatIsNotUtf8GivesAValidUtf8Message) {
  const testing::TempDir dir("farlab-printable");
  const auto file = dir.path() / "bad.json";
  testing::write_text(file, "{\"format\": \"farlab-scenario/1\", \"name\": \"caf\xe9 \xff\"}");
  try {
    read_scenario_file(file);
    FAIL() << "read a scenario that is not UTF-8";
  } catch (const FileError& e) {
    const std::string what = e.what();
    EXPECT_EQ(printable(what), what);
    EXPECT_NE(what.find("ill-formed UTF-8 byte; last read: '\"caf\\xe9 '"), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace farlab
