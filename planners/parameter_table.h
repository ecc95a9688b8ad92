#pragma once

#include <nlohmann/json.hpp>

#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace farlab {

// A planner's parameters by name, bound to the fields of its parameter struct, so the
// command line (--set key=value), the window and run.json all read and write the same values.
class ParameterTable {
 public:
  using Value = std::variant<double*, int*, bool*>;
  struct Entry {
    std::string name;
    std::string doc;
    Value value;
    double min;  // inclusive bounds, checked on set
    double max;
  };

  void add(std::string name, std::string doc, double& value, double min, double max);
  void add(std::string name, std::string doc, int& value, int min, int max);
  void add(std::string name, std::string doc, bool& value);

  const std::vector<Entry>& entries() const { return entries_; }
  const Entry* find(std::string_view name) const;

  // Sets a parameter from text ("0.97", "20000", "true"); throws std::invalid_argument naming
  // the parameter and the problem (unknown name, not a number, out of range).
  void set(std::string_view name, std::string_view text);
  // Sets from "name=value".
  void set_assignment(std::string_view assignment);

  // Every parameter and its value.
  nlohmann::ordered_json to_json() const;
  // Sets every parameter the object names; throws std::invalid_argument like set.
  void from_json(const nlohmann::json& values);
  // The value as text, as set() reads it.
  static std::string text(const Entry& entry);

 private:
  std::vector<Entry> entries_;
};

}  // namespace farlab
