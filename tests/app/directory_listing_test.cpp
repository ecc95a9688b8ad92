#include "app/directory_listing.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "tests/sim/temp_dir.h"

namespace farlab::app {
namespace {

namespace fs = std::filesystem;

using testing::write_text;

class TempDir : public testing::TempDir {
 public:
  TempDir() : testing::TempDir("farlab-directory-listing") {}
};

const std::vector<std::string> kJson = {".json"};

// "name/" for a folder, "name" for a file: one readable line per listing in a failure message.
std::vector<std::string> rows(const std::vector<DirectoryEntry>& entries) {
  std::vector<std::string> out;
  for (const DirectoryEntry& e : entries) out.push_back(e.directory ? e.name + "/" : e.name);
  return out;
}

// A folder holding a bit of everything the browser must sort out.
class DirectoryListing : public ::testing::Test {
 protected:
  DirectoryListing() {
    for (const char* folder : {"beta", "Alpha", "gamma.json", ".git"}) fs::create_directory(dir_.path() / folder);
    for (const char* file : {"zeta.json", "b.json", "A.JSON", "notes.txt", "README", ".hidden.json", "a.json"})
      write_text(dir_.path() / file, "{}");
  }
  const fs::path& path() const { return dir_.path(); }

 private:
  TempDir dir_;
};

TEST_F(DirectoryListing, FoldersFirstThenMatchingFilesEachSortedIgnoringCase) {
  std::string error = "stale";
  EXPECT_EQ(
      rows(list_directory(path(), kJson, &error)),
      (std::vector<std::string>{"../", "Alpha/", "beta/", "gamma.json/", "A.JSON", "a.json", "b.json", "zeta.json"}));
  EXPECT_EQ(error, "");
}

TEST_F(DirectoryListing, NoExtensionsListsEveryFile) {
  EXPECT_EQ(rows(list_directory(path(), {})),
            (std::vector<std::string>{"../", "Alpha/", "beta/", "gamma.json/", "A.JSON", "a.json", "b.json",
                                      "notes.txt", "README", "zeta.json"}));
}

TEST_F(DirectoryListing, SeveralExtensions) {
  const std::vector<std::string> extensions = {".txt", ".json"};
  EXPECT_EQ(rows(list_directory(path(), extensions)),
            (std::vector<std::string>{"../", "Alpha/", "beta/", "gamma.json/", "A.JSON", "a.json", "b.json",
                                      "notes.txt", "zeta.json"}));
}

TEST_F(DirectoryListing, EntriesSayWhetherTheyAreFolders) {
  const std::vector<DirectoryEntry> entries = list_directory(path(), std::vector<std::string>{".txt"});
  EXPECT_EQ(entries, (std::vector<DirectoryEntry>{
                         {"..", true}, {"Alpha", true}, {"beta", true}, {"gamma.json", true}, {"notes.txt", false}}));
}

TEST_F(DirectoryListing, LinksCountAsWhatTheyPointTo) {
  fs::create_directory_symlink(path() / "beta", path() / "delta");
  fs::create_symlink(path() / "b.json", path() / "c.json");
  fs::create_symlink(path() / "missing.json", path() / "broken.json");
  EXPECT_EQ(rows(list_directory(path(), kJson)),
            (std::vector<std::string>{"../", "Alpha/", "beta/", "delta/", "gamma.json/", "A.JSON", "a.json", "b.json",
                                      "c.json", "zeta.json"}));
}

TEST(DirectoryListingRoot, HasNoParentEntry) {
  std::string error;
  const std::vector<DirectoryEntry> entries = list_directory("/", {}, &error);
  EXPECT_EQ(error, "");
  for (const DirectoryEntry& e : entries) EXPECT_NE(e.name, "..");
}

TEST(DirectoryListingRoot, ParentEntryOfARelativeFolder) {
  const std::vector<DirectoryEntry> entries = list_directory(".", {});
  ASSERT_FALSE(entries.empty());
  EXPECT_EQ(entries.front(), (DirectoryEntry{"..", true}));
}

TEST(DirectoryListingErrors, MissingFolderGivesAnEmptyListAndAnError) {
  const TempDir dir;
  const fs::path missing = dir.path() / "missing";
  std::string error;
  EXPECT_TRUE(list_directory(missing, kJson, &error).empty());
  EXPECT_TRUE(error.starts_with(missing.string() + ": cannot list: ")) << error;
  EXPECT_TRUE(list_directory(missing, kJson).empty());  // no place for the error
}

TEST(DirectoryListingErrors, AFileIsNotAFolder) {
  const TempDir dir;
  write_text(dir.path() / "a.json", "{}");
  std::string error;
  EXPECT_TRUE(list_directory(dir.path() / "a.json", kJson, &error).empty());
  EXPECT_TRUE(error.starts_with((dir.path() / "a.json").string() + ": cannot list: ")) << error;
}

TEST(DirectoryListingErrors, EmptyFolderHasOnlyTheParent) {
  const TempDir dir;
  EXPECT_EQ(list_directory(dir.path(), kJson), (std::vector<DirectoryEntry>{{"..", true}}));
}

}  // namespace
}  // namespace farlab::app
