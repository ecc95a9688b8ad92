#include "planners/training_curves.h"

#include <fmt/format.h>

#include <cmath>

namespace farlab {

namespace {

std::string real(double v) { return std::isnan(v) ? "" : fmt::format("{}", v); }

}  // namespace

std::string training_curves_csv(std::span<const TrainingRecord> records, std::span<const std::string> extra_columns) {
  std::string out = "episode,steps,collisions,reward,visited,epsilon,reward_end,reward_poi,reward_col,reward_pow";
  for (const std::string& c : extra_columns) out += fmt::format(",{}", c);
  out += "\n";
  for (const TrainingRecord& r : records) {
    out += fmt::format("{},{},{},{},{},{},{},{},{},{}", r.episode, r.steps, r.collisions, real(r.reward), r.visited,
                       real(r.epsilon), real(r.reward_parts.end), real(r.reward_parts.poi), real(r.reward_parts.col),
                       real(r.reward_parts.pow));
    for (std::size_t k = 0; k < extra_columns.size(); ++k)
      out += fmt::format(",{}", k < r.extra.size() ? real(r.extra[k]) : "");
    out += "\n";
  }
  return out;
}

}  // namespace farlab
