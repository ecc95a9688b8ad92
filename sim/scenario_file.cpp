#include "sim/scenario_file.h"

#include <fmt/format.h>

#include <stdexcept>

#include "sim/atomic_write.h"
#include "sim/json_writer.h"

namespace farlab {

namespace {

Params read_params(const JsonField& f) {
  // Unknown names are refused, not ignored: a misspelt "E_bsae" would otherwise run on the default.
  f.reject_unknown_members(
      {"d_high", "d_mod", "G", "E_base", "alpha", "beta", "CE", "nlr_floor", "terminate_on_collision", "max_steps"},
      "unknown parameter");
  Params p;
  const auto number = [&](std::string_view key, double& out) {
    if (auto m = f.optional_member(key)) out = m->as_number();
  };
  number("d_high", p.d_high);
  number("d_mod", p.d_mod);
  number("G", p.G);
  number("E_base", p.E_base);
  number("alpha", p.alpha);
  number("beta", p.beta);
  number("CE", p.CE);
  if (auto m = f.optional_member("nlr_floor")) p.nlr_floor = m->as_int();
  if (auto m = f.optional_member("terminate_on_collision")) p.terminate_on_collision = m->as_bool();
  if (auto m = f.optional_member("max_steps")) p.max_steps = m->as_optional_int();
  return p;
}

nlohmann::ordered_json params_to_json(const Params& p) {
  nlohmann::ordered_json j;
  j["d_high"] = p.d_high;
  j["d_mod"] = p.d_mod;
  j["G"] = p.G;
  j["E_base"] = p.E_base;
  j["alpha"] = p.alpha;
  j["beta"] = p.beta;
  j["CE"] = p.CE;
  j["nlr_floor"] = p.nlr_floor;
  j["terminate_on_collision"] = p.terminate_on_collision;
  j["max_steps"] = p.max_steps ? nlohmann::ordered_json(*p.max_steps) : nlohmann::ordered_json(nullptr);
  return j;
}

}  // namespace

std::string_view scenario_format(const Scenario& s) { return s.no_fly.empty() ? kScenarioFormat : kScenarioFormatV2; }

Scenario read_scenario_field(const JsonField& f) {
  const std::string_view format = f.require_format_of({kScenarioFormat, kScenarioFormatV2});
  f.reject_unknown_members(
      {"format", "name", "width", "height", "base", "fires", "obstacles", "pois", "no_fly", "params"}, "unknown field");
  Scenario s;
  if (auto m = f.optional_member("name")) s.name = m->as_string();
  s.width = f.member("width").as_int();
  s.height = f.member("height").as_int();
  if (auto m = f.optional_member("base")) s.base = m->as_cell();
  s.fires = f.member("fires").as_cells();
  s.obstacles = f.member("obstacles").as_cells();
  s.pois = f.member("pois").as_cells();
  if (auto m = f.optional_member("no_fly")) {
    if (format == kScenarioFormat) m->fail(fmt::format("needs format {}", json_quoted(kScenarioFormatV2)));
    s.no_fly = m->as_cells();
  }
  if (auto m = f.optional_member("params")) s.params = read_params(*m);
  if (auto problem = find_scenario_problem(s)) f.fail_at(problem->field, problem->message);
  return s;
}

Scenario scenario_from_json(const nlohmann::json& json, std::string_view source_name) {
  return read_scenario_field(JsonField(json, source_name));
}

Scenario read_scenario_file(const std::filesystem::path& path) {
  const std::string source = path.string();
  return scenario_from_json(parse_json_text(read_file_bytes(path), source), source);
}

nlohmann::ordered_json scenario_to_json(const Scenario& s) {
  if (auto problem = find_scenario_problem(s))
    throw std::invalid_argument(fmt::format("cannot write scenario: {}: {}", problem->field, problem->message));
  nlohmann::ordered_json j;
  j["format"] = std::string(scenario_format(s));
  j["name"] = s.name;
  j["width"] = s.width;
  j["height"] = s.height;
  j["base"] = cell_to_json(s.base);
  j["fires"] = cells_to_json(s.fires);
  j["obstacles"] = cells_to_json(s.obstacles);
  j["pois"] = cells_to_json(s.pois);
  if (!s.no_fly.empty()) j["no_fly"] = cells_to_json(s.no_fly);
  j["params"] = params_to_json(s.params);
  return j;
}

void write_scenario_file(const std::filesystem::path& path, const Scenario& scenario) {
  write_file_atomically(path, to_file_text(scenario_to_json(scenario)));
}

}  // namespace farlab
