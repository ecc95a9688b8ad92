#include "planners/registry.h"

#include <fmt/format.h>

#include <stdexcept>

#include "planners/shield_params.h"

namespace farlab {

namespace {

template <typename Range, typename Name>
std::string joined(const Range& items, Name name) {
  std::string out;
  for (const auto& item : items) out += (out.empty() ? "" : ", ") + std::string(name(item));
  return out;
}

}  // namespace

PlannerValues PlannerInfo::values(std::string_view preset) const {
  const PlannerPreset* chosen = preset.empty() ? &presets.front() : nullptr;
  for (const PlannerPreset& p : presets)
    if (p.name == preset) chosen = &p;
  if (!chosen)
    throw std::invalid_argument(fmt::format("{}: unknown preset '{}' (known: {})", name, preset,
                                            joined(presets, [](const PlannerPreset& p) { return p.name; })));
  PlannerValues values(name, chosen->name, parameters);
  for (const auto& [parameter, value] : chosen->changes) values.set(parameter, value);
  return values;
}

std::unique_ptr<Planner> PlannerInfo::make(std::shared_ptr<const Field> field, const PlannerValues& values,
                                           std::uint64_t seed) const {
  if (values.planner() != name || &values.spec() != parameters.get())
    throw std::invalid_argument(fmt::format("{}: values of planner '{}'", name, values.planner()));
  return make_planner(std::move(field), values, seed);
}

void PlannerRegistry::add(PlannerInfo info) {
  const PlannerValues defaults(info.name, "", info.parameters);
  for (const ParameterSpec& s : shield_parameter_specs())
    if (!defaults.has(s.name))
      throw std::invalid_argument(
          fmt::format("{}: its parameters lack every planner's {} (ParameterSchema adds them)", info.name, s.name));
  planners_.push_back(std::move(info));
}

const PlannerInfo* PlannerRegistry::find(std::string_view name) const {
  for (const PlannerInfo& p : planners_)
    if (p.name == name) return &p;
  return nullptr;
}

const PlannerInfo& PlannerRegistry::at(std::string_view name) const {
  if (const PlannerInfo* info = find(name)) return *info;
  throw std::invalid_argument(fmt::format("unknown planner '{}' (known: {})", name,
                                          joined(planners_, [](const PlannerInfo& p) { return p.name; })));
}

std::unique_ptr<Planner> PlannerRegistry::make(std::string_view name, std::shared_ptr<const Field> field,
                                               std::uint64_t seed, std::string_view preset) const {
  const PlannerInfo& info = at(name);
  return info.make(std::move(field), info.values(preset), seed);
}

std::unique_ptr<Planner> PlannerRegistry::make(std::shared_ptr<const Field> field, const PlannerValues& values,
                                               std::uint64_t seed) const {
  return at(values.planner()).make(std::move(field), values, seed);
}

}  // namespace farlab
