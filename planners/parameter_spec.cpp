#include "planners/parameter_spec.h"

#include <fmt/format.h>

#include <stdexcept>

#include "sim/number_text.h"

namespace farlab {

PlannerValues::PlannerValues(std::string planner, std::string preset, std::shared_ptr<const ParameterSpecs> spec)
    : planner_(std::move(planner)), preset_(std::move(preset)), spec_(std::move(spec)) {
  for (const ParameterSpec& s : *spec_) values_.push_back(s.default_value);
}

int PlannerValues::index(std::string_view name) const {
  for (std::size_t i = 0; i < spec_->size(); ++i)
    if ((*spec_)[i].name == name) return static_cast<int>(i);
  return -1;
}

int PlannerValues::known(std::string_view name) const {
  const int i = index(name);
  if (i >= 0) return i;
  std::string names;
  for (const ParameterSpec& s : *spec_) names += (names.empty() ? "" : ", ") + s.name;
  throw std::invalid_argument(fmt::format("{}: unknown parameter (this planner has: {})", name, names));
}

const ParameterValue& PlannerValues::value(std::string_view name) const {
  return values_[static_cast<std::size_t>(known(name))];
}

void PlannerValues::set(std::string_view name, std::string_view text) {
  const auto i = static_cast<std::size_t>(known(name));
  const ParameterSpec& s = (*spec_)[i];
  // One wording with the command line's numeric flags: "episodes: must be an integer from 1 to 100000000".
  const auto read = [&](auto range) {
    const auto v = read_number(text, range);
    if (!v) throw std::invalid_argument(fmt::format("{}: must be {}", name, accepted_numbers(range)));
    values_[i] = *v;
  };
  if (std::holds_alternative<double>(s.default_value))
    read(RealRange{s.min, s.max});
  else if (std::holds_alternative<int>(s.default_value))
    read(IntegerRange<int>{static_cast<int>(s.min), static_cast<int>(s.max)});
  else if (text == "true" || text == "1")
    values_[i] = true;
  else if (text == "false" || text == "0")
    values_[i] = false;
  else
    throw std::invalid_argument(fmt::format("{}: must be true or false", name));
}

void PlannerValues::set(std::string_view name, const ParameterValue& value) {
  const ParameterSpec& s = (*spec_)[static_cast<std::size_t>(known(name))];
  if (std::holds_alternative<double>(s.default_value) && std::holds_alternative<int>(value))
    return set(name, ParameterValue(static_cast<double>(std::get<int>(value))));
  if (value.index() != s.default_value.index())
    throw std::invalid_argument(fmt::format("{}: {} is not a value of this parameter's type", name, text(value)));
  set(name, text(value));
}

void PlannerValues::set_assignment(std::string_view assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string_view::npos) throw std::invalid_argument(fmt::format("{}: expected NAME=VALUE", assignment));
  set(assignment.substr(0, eq), assignment.substr(eq + 1));
}

void PlannerValues::from_json(const nlohmann::json& values) {
  if (!values.is_object()) throw std::invalid_argument("parameters: expected an object");
  for (const auto& [name, value] : values.items()) {
    if (value.is_boolean())
      set(name, value.get<bool>() ? "true" : "false");
    else if (value.is_number_integer())
      set(name, fmt::format("{}", value.get<long long>()));
    else if (value.is_number())
      set(name, fmt::format("{}", value.get<double>()));
    else
      throw std::invalid_argument(fmt::format("{}: expected a number or true/false", name));
  }
}

nlohmann::ordered_json PlannerValues::to_json() const {
  nlohmann::ordered_json j = nlohmann::ordered_json::object();
  for (std::size_t i = 0; i < values_.size(); ++i) std::visit([&](auto v) { j[(*spec_)[i].name] = v; }, values_[i]);
  return j;
}

std::string PlannerValues::text(const ParameterValue& value) {
  if (const auto* d = std::get_if<double>(&value)) return fmt::format("{}", *d);
  if (const auto* i = std::get_if<int>(&value)) return fmt::format("{}", *i);
  return std::get<bool>(value) ? "true" : "false";
}

}  // namespace farlab
