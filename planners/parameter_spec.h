#pragma once

#include <nlohmann/json.hpp>

#include <memory>
#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

namespace farlab {

// One parameter's value: a real, an integer or a flag.
using ParameterValue = std::variant<double, int, bool>;

// One parameter of a planner kind, known without a planner (OpenSpiel's parameter
// specification): its name, its default (which gives its type), its inclusive range and its doc.
struct ParameterSpec {
  std::string name;
  std::string doc;
  ParameterValue default_value;
  double min = 0;  // inclusive bounds, checked on set; a flag's are 0..1
  double max = 1;
};
using ParameterSpecs = std::vector<ParameterSpec>;

// A named preset as data: the values that differ from the defaults, and in one sentence what the
// preset adds to the paper's algorithm (search, replay, shaping, masks...), so that a reader of a
// result can tell what learned it from what searched for it.
struct PlannerPreset {
  std::string name;
  std::string description;
  std::vector<std::pair<std::string, ParameterValue>> changes;
};

// The complete values of one planner kind: its name, the preset they start from and a value
// for every parameter of its spec, so that the command line (--set key=value), the window,
// run.json and planner files all read and write the same values.
class PlannerValues {
 public:
  // Every parameter at its default.
  PlannerValues(std::string planner, std::string preset, std::shared_ptr<const ParameterSpecs> spec);

  const std::string& planner() const { return planner_; }
  const std::string& preset() const { return preset_; }
  const ParameterSpecs& spec() const { return *spec_; }
  const std::vector<ParameterValue>& values() const { return values_; }
  bool has(std::string_view name) const { return index(name) >= 0; }
  // The value of a parameter; throws std::invalid_argument for an unknown name.
  const ParameterValue& value(std::string_view name) const;

  // Sets a parameter from text ("0.97", "20000", "true"); throws std::invalid_argument naming
  // the parameter and the problem (unknown name, not a number, out of range).
  void set(std::string_view name, std::string_view text);
  // Sets a parameter to a typed value (an integer also sets a real); throws like set.
  void set(std::string_view name, const ParameterValue& value);
  // Sets from "name=value".
  void set_assignment(std::string_view assignment);
  // Sets every parameter the object names; throws std::invalid_argument like set.
  void from_json(const nlohmann::json& values);
  // Every parameter and its value, in the spec's order.
  nlohmann::ordered_json to_json() const;
  // A value as text, as set() reads it.
  static std::string text(const ParameterValue& value);

  friend bool operator==(const PlannerValues& a, const PlannerValues& b) {
    return a.planner_ == b.planner_ && a.preset_ == b.preset_ && a.values_ == b.values_;
  }

 private:
  int index(std::string_view name) const;
  int known(std::string_view name) const;  // index(), or throws the unknown-parameter error

  std::string planner_;
  std::string preset_;
  std::shared_ptr<const ParameterSpecs> spec_;
  std::vector<ParameterValue> values_;
};

}  // namespace farlab
