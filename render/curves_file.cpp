#include "render/curves_file.h"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>

#include "sim/file_error.h"
#include "sim/json_reader.h"

namespace farlab::render {

namespace {

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
  return s;
}

std::vector<std::string_view> split(std::string_view line) {
  std::vector<std::string_view> cells;
  for (std::size_t start = 0;;) {
    const std::size_t comma = line.find(',', start);
    cells.push_back(trim(line.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start)));
    if (comma == std::string_view::npos) return cells;
    start = comma + 1;
  }
}

// A number as written, or NaN for an empty cell and nan; nothing for anything else.
std::optional<double> number(std::string_view cell) {
  if (cell.empty() || cell == "nan" || cell == "NaN" || cell == "-nan") return std::numeric_limits<double>::quiet_NaN();
  if (cell.front() == '+') cell.remove_prefix(1);
  double value = 0;
  const auto [end, error] = std::from_chars(cell.data(), cell.data() + cell.size(), value);
  if (error != std::errc() || end != cell.data() + cell.size()) return std::nullopt;
  return value;
}

}  // namespace

const std::vector<double>* CurveTable::find(std::string_view name) const {
  const auto it = std::find(names.begin(), names.end(), name);
  return it == names.end() ? nullptr : &columns[it - names.begin()];
}

CurveTable parse_curves(std::string_view text, std::string_view source) {
  const std::string file(source);
  CurveTable t;
  std::size_t line_number = 0;
  bool header = true;
  for (std::size_t start = 0; start < text.size();) {
    const std::size_t end = std::min(text.find('\n', start), text.size());
    const std::string_view line = trim(text.substr(start, end - start));
    start = end + 1;
    ++line_number;
    if (line.empty()) continue;
    const auto cells = split(line);
    const std::string where = fmt::format("line {}", line_number);
    if (header) {
      for (std::string_view c : cells) {
        if (c.empty()) throw FileError(file, where, "a column has no name");
        if (std::find(t.names.begin(), t.names.end(), c) != t.names.end())
          throw FileError(file, where, fmt::format("column {} appears twice", c));
        t.names.emplace_back(c);
      }
      t.columns.resize(t.names.size());
      for (std::string_view required : kRequiredCurveColumns)
        if (!t.find(required)) throw FileError(file, where, fmt::format("no column {} in the header", required));
      header = false;
      continue;
    }
    if (cells.size() != t.names.size())
      throw FileError(file, where, fmt::format("{} values for {} columns", cells.size(), t.names.size()));
    for (std::size_t i = 0; i < cells.size(); ++i) {
      const auto value = number(cells[i]);
      if (!value) throw FileError(file, where, fmt::format("{}: not a number: {}", t.names[i], cells[i]));
      t.columns[i].push_back(*value);
    }
  }
  if (header) throw FileError(file, "", "no header line");
  if (t.rows() == 0) throw FileError(file, "", "no episodes after the header");
  for (double e : *t.find("episode"))
    if (!std::isfinite(e)) throw FileError(file, "episode", "every row needs an episode number");
  return t;
}

CurveTable read_curves_file(const std::filesystem::path& path) {
  return parse_curves(read_file_bytes(path), path.string());
}

}  // namespace farlab::render
