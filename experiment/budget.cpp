#include "experiment/budget.h"

#include <fmt/format.h>

#include <stdexcept>

#include "sim/number_text.h"

namespace farlab::experiment {

void BudgetTable::add(std::string_view text) {
  const auto fail = [&](std::string_view problem) {
    throw std::invalid_argument(fmt::format("--budget {}: {}", text, problem));
  };
  const std::size_t eq = text.find('=');
  if (eq == std::string_view::npos || eq == 0 || eq + 1 == text.size())
    fail("expected PLANNER=EPISODES or PLANNER=SECONDSs, e.g. qlearning=200000 or ddqn=60s");
  const std::string name(text.substr(0, eq));
  std::string_view value = text.substr(eq + 1);
  TrainingBudget& b = budgets_[name];
  if (value.back() == 's') {
    value.remove_suffix(1);
    const auto seconds = read_number(value, RealRange{.min = 0, .above = true});
    if (!seconds) fail("seconds must be a positive number before the s, e.g. 60s");
    if (b.seconds > 0) fail(fmt::format("{} already has a budget in seconds", name));
    b.seconds = *seconds;
  } else {
    const auto episodes = read_number(value, IntegerRange<int>{1});
    if (!episodes) fail("episodes must be a positive whole number (or seconds: a number followed by s)");
    if (b.episodes > 0) fail(fmt::format("{} already has a budget in episodes", name));
    b.episodes = *episodes;
  }
}

TrainingBudget BudgetTable::of(std::string_view planner, std::string_view preset) const {
  if (const auto it = budgets_.find(fmt::format("{}:{}", planner, preset)); it != budgets_.end()) return it->second;
  if (const auto it = budgets_.find(planner); it != budgets_.end()) return it->second;
  return {};
}

std::vector<std::string> BudgetTable::names() const {
  std::vector<std::string> out;
  for (const auto& [name, budget] : budgets_) out.push_back(name);
  return out;
}

std::string describe_budget(const TrainingBudget& b) {
  if (b.episodes > 0 && b.seconds > 0) return fmt::format("{} episodes or {} s", b.episodes, b.seconds);
  if (b.episodes > 0) return fmt::format("{} episodes", b.episodes);
  if (b.seconds > 0) return fmt::format("{} s", b.seconds);
  return "the preset's default";
}

}  // namespace farlab::experiment
