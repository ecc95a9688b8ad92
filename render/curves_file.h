#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace farlab::render {

// A training run's per-episode records as curves.csv holds them (one row per episode; columns
// episode, steps, collisions, reward, visited, epsilon and any a planner adds, such as loss).
struct CurveTable {
  std::vector<std::string> names;            // column names, in file order
  std::vector<std::vector<double>> columns;  // one vector per name; NaN for an empty or "nan" cell
  int episodes_per_row = 1;                  // a thinned table (the window's preview) holds every n-th episode

  std::size_t rows() const { return columns.empty() ? 0 : columns.front().size(); }
  // The column of that name, or null.
  const std::vector<double>* find(std::string_view name) const;
};

// The columns every curves file must have: the x axis and the paper's Figures 2-5.
inline constexpr std::string_view kRequiredCurveColumns[] = {"episode", "steps", "collisions", "reward", "visited"};

// Parses curves CSV text; throws FileError naming `source`, the line and the column.
CurveTable parse_curves(std::string_view text, std::string_view source);
// Reads a curves.csv file; throws FileError.
CurveTable read_curves_file(const std::filesystem::path& path);

}  // namespace farlab::render
