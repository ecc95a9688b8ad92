#include "planners/planner_file.h"

#include <fmt/format.h>

#include <stdexcept>

#include "sim/file_error.h"
#include "sim/json_reader.h"
#include "sim/printable.h"
#include "sim/scenario_file.h"

namespace farlab {

namespace {

constexpr std::string_view kFormat = "farlab-planner/1";

}  // namespace

std::string planner_file_text(const Planner& planner) {
  nlohmann::ordered_json file;
  file["format"] = kFormat;
  file["planner"] = planner.name();
  file["preset"] = planner.preset();
  file["scenario"] = scenario_to_json(planner.field().scenario());
  file["state"] = planner.save();
  return file.dump();
}

std::unique_ptr<Planner> read_planner_file(const std::filesystem::path& path, std::shared_ptr<const Field> field,
                                           const PlannerRegistry& registry) {
  const std::string source = path.string();
  const nlohmann::json saved = parse_json_text(read_file_bytes(path), source);
  const JsonField root(saved, source);
  root.require_format(kFormat);
  root.reject_unknown_members({"format", "planner", "preset", "scenario", "state"}, "is not part of a planner file");
  const std::string name = root.member("planner").as_string();
  const std::string preset = root.member("preset").as_string();
  try {
    const Scenario trained_on = read_scenario_field(root.member("scenario"));
    if (trained_on != field->scenario()) {
      const std::string& drawn = field->scenario().name;
      throw std::invalid_argument(
          trained_on.name == drawn
              ? fmt::format("trained on another version of scenario {} (its cells or parameters differ)", drawn)
              : fmt::format("trained on scenario {}, not on {}", trained_on.name, drawn));
    }
    const nlohmann::json& state = root.member("state").json();
    try {
      // The values the state was saved with; without any, load() names what is wrong with it.
      PlannerValues values = registry.at(name).values(preset);
      if (state.is_object() && state.contains("parameters")) values.from_json(state["parameters"]);
      std::unique_ptr<Planner> planner = registry.make(std::move(field), values, 0);
      planner->load(state);
      return planner;
    } catch (const nlohmann::json::exception& e) {
      throw FileError(source, "state", fmt::format("not a saved {} planner ({})", name, e.what()));
    }
  } catch (const std::invalid_argument& e) {
    // Names from the file (its scenario's, its planner's) reach these messages.
    throw std::invalid_argument(printable(e.what()));
  }
}

}  // namespace farlab
