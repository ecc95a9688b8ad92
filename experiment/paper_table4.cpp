#include "experiment/paper_table4.h"

#include <array>

namespace farlab::experiment {

namespace {

struct Entry {
  std::string_view preset;
  Configuration configuration;
  PaperRow row;
};

// Table IV of the paper, columns EC, SR, CR. Its third block is headed "Forest 10 (12x12)": the
// 12x12 grid and the 64-PoI rows make it Forest12.
constexpr std::array<Entry, 9> kTable4 = {{
    {"forest8", {16, 8, 4}, {0.73, 1.00, 0.90}},
    {"forest8", {8, 4, 2}, {0.82, 1.00, 0.97}},
    {"forest8", {4, 2, 0}, {0.86, 1.00, 1.00}},
    {"forest10", {32, 16, 8}, {0.59, 1.00, 0.89}},
    {"forest10", {16, 8, 4}, {0.68, 1.00, 0.95}},
    {"forest10", {8, 4, 0}, {0.77, 1.00, 0.98}},
    {"forest12", {64, 32, 16}, {0.03, 1.00, 0.83}},
    {"forest12", {32, 16, 8}, {0.48, 1.00, 0.93}},
    {"forest12", {16, 8, 0}, {0.61, 1.00, 0.98}},
}};

}  // namespace

std::optional<PaperRow> paper_table4(std::string_view preset, const Configuration& configuration) {
  for (const Entry& e : kTable4)
    if (e.preset == preset && e.configuration == configuration) return e.row;
  return std::nullopt;
}

}  // namespace farlab::experiment
