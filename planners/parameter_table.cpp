#include "planners/parameter_table.h"

#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <stdexcept>

namespace farlab {

void ParameterTable::add(std::string name, std::string doc, double& value, double min, double max) {
  entries_.push_back({std::move(name), std::move(doc), &value, min, max});
}

void ParameterTable::add(std::string name, std::string doc, int& value, int min, int max) {
  entries_.push_back({std::move(name), std::move(doc), &value, static_cast<double>(min), static_cast<double>(max)});
}

void ParameterTable::add(std::string name, std::string doc, bool& value) {
  entries_.push_back({std::move(name), std::move(doc), &value, 0, 1});
}

const ParameterTable::Entry* ParameterTable::find(std::string_view name) const {
  for (const Entry& e : entries_)
    if (e.name == name) return &e;
  return nullptr;
}

namespace {

std::string names(const std::vector<ParameterTable::Entry>& entries) {
  std::string out;
  for (const auto& e : entries) out += (out.empty() ? "" : ", ") + e.name;
  return out;
}

template <typename T>
bool parse_number(std::string_view text, T& out) {
  const char* end = text.data() + text.size();
  auto [at, ec] = std::from_chars(text.data(), end, out);
  return ec == std::errc() && at == end;
}

}  // namespace

void ParameterTable::set(std::string_view name, std::string_view text) {
  const Entry* e = find(name);
  if (!e)
    throw std::invalid_argument(fmt::format("unknown parameter '{}' (this planner has: {})", name, names(entries_)));
  const auto range_error = [&] {
    return std::invalid_argument(fmt::format("{}: {} is outside {}..{}", name, text, e->min, e->max));
  };
  if (auto* d = std::get_if<double*>(&e->value)) {
    double v;
    if (!parse_number(text, v) || !std::isfinite(v))
      throw std::invalid_argument(fmt::format("{}: '{}' is not a finite number", name, text));
    if (v < e->min || v > e->max) throw range_error();
    **d = v;
  } else if (auto* i = std::get_if<int*>(&e->value)) {
    int v;
    if (!parse_number(text, v)) throw std::invalid_argument(fmt::format("{}: '{}' is not an integer", name, text));
    if (v < e->min || v > e->max) throw range_error();
    **i = v;
  } else {
    bool* b = std::get<bool*>(e->value);
    if (text == "true" || text == "1")
      *b = true;
    else if (text == "false" || text == "0")
      *b = false;
    else
      throw std::invalid_argument(fmt::format("{}: '{}' is not true or false", name, text));
  }
}

void ParameterTable::set_assignment(std::string_view assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string_view::npos) throw std::invalid_argument(fmt::format("'{}': expected name=value", assignment));
  set(assignment.substr(0, eq), assignment.substr(eq + 1));
}

std::string ParameterTable::text(const Entry& e) {
  if (auto* d = std::get_if<double*>(&e.value)) return fmt::format("{}", **d);
  if (auto* i = std::get_if<int*>(&e.value)) return fmt::format("{}", **i);
  return *std::get<bool*>(e.value) ? "true" : "false";
}

nlohmann::ordered_json ParameterTable::to_json() const {
  nlohmann::ordered_json j = nlohmann::ordered_json::object();
  for (const Entry& e : entries_) std::visit([&](auto* v) { j[e.name] = *v; }, e.value);
  return j;
}

void ParameterTable::from_json(const nlohmann::json& values) {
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

}  // namespace farlab
