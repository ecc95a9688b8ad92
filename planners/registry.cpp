#include "planners/registry.h"

#include <fmt/format.h>

#include <stdexcept>

namespace farlab {

void PlannerRegistry::add(PlannerInfo info) { planners_.push_back(std::move(info)); }

const PlannerInfo* PlannerRegistry::find(std::string_view name) const {
  for (const PlannerInfo& p : planners_)
    if (p.name == name) return &p;
  return nullptr;
}

namespace {

template <typename Range, typename Name>
std::string joined(const Range& items, Name name) {
  std::string out;
  for (const auto& item : items) out += (out.empty() ? "" : ", ") + std::string(name(item));
  return out;
}

}  // namespace

std::unique_ptr<Planner> PlannerRegistry::make(std::string_view name, std::shared_ptr<const Field> field,
                                               std::uint64_t seed, std::string_view preset) const {
  const PlannerInfo* info = find(name);
  if (!info)
    throw std::invalid_argument(fmt::format("unknown planner '{}' (known: {})", name,
                                            joined(planners_, [](const PlannerInfo& p) { return p.name; })));
  const std::string chosen = preset.empty() ? info->presets.front() : std::string(preset);
  bool known = false;
  for (const std::string& p : info->presets) known = known || p == chosen;
  if (!known)
    throw std::invalid_argument(fmt::format("{}: unknown preset '{}' (known: {})", name, chosen,
                                            joined(info->presets, [](const std::string& p) { return p; })));
  return info->make(std::move(field), seed, chosen);
}

}  // namespace farlab
