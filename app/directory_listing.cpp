#include "app/directory_listing.h"

#include <fmt/format.h>

#include <algorithm>
#include <string_view>
#include <system_error>

namespace farlab::app {

namespace fs = std::filesystem;

namespace {

char lower(char c) { return c >= 'A' && c <= 'Z' ? static_cast<char>(c - 'A' + 'a') : c; }

bool ends_with_ignoring_case(std::string_view name, std::string_view suffix) {
  return name.size() >= suffix.size() &&
         std::equal(suffix.begin(), suffix.end(), name.end() - static_cast<std::ptrdiff_t>(suffix.size()),
                    [](char a, char b) { return lower(a) == lower(b); });
}

// Ignoring case, then by bytes so that "a.json" and "A.json" still come in a fixed order.
bool name_before(const DirectoryEntry& a, const DirectoryEntry& b) {
  const auto by_lower = [](char x, char y) { return lower(x) < lower(y); };
  if (std::lexicographical_compare(a.name.begin(), a.name.end(), b.name.begin(), b.name.end(), by_lower)) return true;
  if (std::lexicographical_compare(b.name.begin(), b.name.end(), a.name.begin(), a.name.end(), by_lower)) return false;
  return a.name < b.name;
}

bool wanted(std::string_view name, std::span<const std::string> extensions) {
  return extensions.empty() || std::any_of(extensions.begin(), extensions.end(), [&](const std::string& extension) {
           return ends_with_ignoring_case(name, extension);
         });
}

bool at_root(const fs::path& folder) {
  std::error_code ec;
  const fs::path absolute = fs::absolute(folder, ec);
  return (ec ? folder : absolute).lexically_normal().relative_path().empty();
}

}  // namespace

std::vector<DirectoryEntry> list_directory(const fs::path& folder, std::span<const std::string> extensions,
                                           std::string* error) {
  if (error) error->clear();
  const auto fail = [&](std::error_code ec) {
    if (error) *error = fmt::format("{}: cannot list: {}", folder.string(), ec.message());
    return std::vector<DirectoryEntry>{};
  };
  std::error_code ec;
  fs::directory_iterator it(folder, ec);
  if (ec) return fail(ec);
  std::vector<DirectoryEntry> folders, files;
  // increment() ends the loop on an error; the check after it tells that from the end of the folder.
  for (; it != fs::directory_iterator(); it.increment(ec)) {
    std::string name = it->path().filename().string();
    if (name.starts_with('.')) continue;
    // Not throwing: a broken link, or an entry removed since the folder was read, is left out.
    std::error_code kind_ec;
    if (it->is_directory(kind_ec))
      folders.push_back({std::move(name), true});
    else if (it->is_regular_file(kind_ec) && wanted(name, extensions))
      files.push_back({std::move(name), false});
  }
  if (ec) return fail(ec);
  std::sort(folders.begin(), folders.end(), name_before);
  std::sort(files.begin(), files.end(), name_before);

  std::vector<DirectoryEntry> out;
  out.reserve(folders.size() + files.size() + 1);
  if (!at_root(folder)) out.push_back({"..", true});
  out.insert(out.end(), folders.begin(), folders.end());
  out.insert(out.end(), files.begin(), files.end());
  return out;
}

}  // namespace farlab::app
