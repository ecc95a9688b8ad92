#include "sim/scenario.h"

#include <fmt/format.h>

#include <map>

#include <string_view>
#include "sim/fire_timeline.h"

namespace farlab {

namespace {

bool inside(const Scenario& s, Cell c) { return c.x >= 0 && c.y >= 0 && c.x < s.width && c.y < s.height; }

}  // namespace

std::optional<ScenarioProblem> find_scenario_problem(const Scenario& s) {
  for (auto [name, side] : {std::pair<const char*, int>{"width", s.width}, {"height", s.height}})
    if (side < kMinFieldSide || side > kMaxFieldSide)
      return ScenarioProblem{name, fmt::format("is {}, outside {}..{}", side, kMinFieldSide, kMaxFieldSide)};
  const auto outside = [&](Cell c) {
    return fmt::format("cell {} is outside the {}x{} field", to_string(c), s.width, s.height);
  };
  if (!inside(s, s.base)) return ScenarioProblem{"base", outside(s.base)};

  // Every cell holds at most one thing; the first list to claim a cell owns it.
  std::map<Cell, std::string> owner{{s.base, "base"}};
  const std::pair<std::string_view, const std::vector<Cell>*> lists[] = {
      {"fires", &s.fires}, {"obstacles", &s.obstacles}, {"pois", &s.pois}, {"no_fly", &s.no_fly}};
  for (const auto& [list, cells] : lists) {
    for (std::size_t i = 0; i < cells->size(); ++i) {
      const Cell c = (*cells)[i];
      const std::string field = fmt::format("{}[{}]", list, i);
      if (!inside(s, c)) return ScenarioProblem{field, outside(c)};
      auto [at, fresh] = owner.emplace(c, field);
      if (fresh) continue;
      if (at->second.starts_with(fmt::format("{}[", list)))
        return ScenarioProblem{field, fmt::format("cell {} is duplicated (also {})", to_string(c), at->second)};
      return ScenarioProblem{field, fmt::format("cell {} is already used by {}", to_string(c), at->second)};
    }
  }
  if (s.pois.size() > static_cast<std::size_t>(kMaxPois))
    return ScenarioProblem{"pois", fmt::format("has {} PoIs, more than the {} supported", s.pois.size(), kMaxPois)};
  if (s.fleet < 1 || s.fleet > kMaxFleet)
    return ScenarioProblem{"fleet.size", fmt::format("is {}, outside 1..{}", s.fleet, kMaxFleet)};
  if (auto p = find_param_problem(s.params)) return ScenarioProblem{"params." + p->field, p->message};
  if (s.dynamics) {
    if (auto p = find_dynamics_problem(*s.dynamics)) return ScenarioProblem{"dynamics." + p->field, p->message};
    if (const double ticks = fire_tick_bound(s); ticks > kMaxFireTicks)
      return ScenarioProblem{"dynamics.every",
                             fmt::format("the fire could tick {} times in one episode, more than the {} supported: "
                                         "raise every or set params.max_steps",
                                         ticks, kMaxFireTicks)};
  }
  return std::nullopt;
}

}  // namespace farlab
