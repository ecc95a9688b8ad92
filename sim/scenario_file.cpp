#include "sim/scenario_file.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <stdexcept>

#include "sim/atomic_write.h"
#include "sim/json_writer.h"
#include "sim/number_text.h"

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

// dynamics.seed: any 64-bit unsigned integer, as a JSON number or, for readers whose numbers are
// doubles, a string of decimal digits.
std::uint64_t read_seed(const JsonField& f) {
  const nlohmann::json& v = f.json();
  constexpr std::string_view expected = "must be an integer from 0 to 18446744073709551615 (a number or a string)";
  if (v.is_number_unsigned()) return v.get<std::uint64_t>();
  if (v.is_string()) {
    const std::string& text = v.get_ref<const std::string&>();
    if (const auto seed = read_number(text, IntegerRange<std::uint64_t>{})) return *seed;
    f.fail(fmt::format("{}, got {}", expected, json_quoted(text)));
  }
  f.fail(fmt::format("{}, got {}", expected, describe_json(v)));
}

}  // namespace

Dynamics read_dynamics(const JsonField& f) {
  f.reject_unknown_members({"every", "p_burn", "wind_to", "wind_speed", "seed", "flee"}, "unknown field");
  Dynamics d;
  if (auto m = f.optional_member("every")) d.every = m->as_int();
  if (auto m = f.optional_member("p_burn")) d.p_burn = m->as_number();
  if (auto m = f.optional_member("wind_to")) {
    const std::string name = m->as_string();
    const auto wind = wind_from_name(name);
    if (!wind) m->fail(fmt::format("unknown direction {} (expected N, NE, E, SE, S, SW, W or NW)", json_quoted(name)));
    d.wind_to = *wind;
  }
  if (auto m = f.optional_member("wind_speed")) d.wind_speed = m->as_number();
  if (auto m = f.optional_member("seed")) d.seed = read_seed(*m);
  if (auto m = f.optional_member("flee")) d.flee = m->as_bool();
  return d;
}

nlohmann::ordered_json dynamics_to_json(const Dynamics& d) {
  nlohmann::ordered_json j;
  j["every"] = d.every;
  j["p_burn"] = d.p_burn;
  j["wind_to"] = std::string(wind_name(d.wind_to));
  j["wind_speed"] = d.wind_speed;
  j["seed"] = d.seed;
  j["flee"] = d.flee;
  return j;
}

std::string_view scenario_format(const Scenario& s) {
  if (s.fleet > 1) return kScenarioFormatV3;
  return s.no_fly.empty() && !s.dynamics ? kScenarioFormat : kScenarioFormatV2;
}

Scenario read_scenario_field(const JsonField& f) {
  constexpr std::array<std::string_view, 3> formats = {kScenarioFormat, kScenarioFormatV2, kScenarioFormatV3};
  const std::string_view format = f.require_format({formats[0], formats[1], formats[2]});
  const int version = static_cast<int>(std::find(formats.begin(), formats.end(), format) - formats.begin()) + 1;
  // A feature of a later version in an earlier file is refused: an older reader would drop it.
  const auto require = [&](const JsonField& m, int needed) {
    if (version < needed)
      m.fail(fmt::format("needs format {} (the file says {})", json_quoted(formats[needed - 1]), json_quoted(format)));
  };
  f.reject_unknown_members({"format", "name", "width", "height", "base", "fires", "obstacles", "pois", "params",
                            "dynamics", "no_fly", "fleet"},
                           "unknown field");
  Scenario s;
  if (auto m = f.optional_member("name")) s.name = m->as_string();
  s.width = f.member("width").as_int();
  s.height = f.member("height").as_int();
  if (auto m = f.optional_member("base")) s.base = m->as_cell();
  s.fires = f.member("fires").as_cells();
  s.obstacles = f.member("obstacles").as_cells();
  s.pois = f.member("pois").as_cells();
  if (auto m = f.optional_member("no_fly")) {
    require(*m, 2);
    s.no_fly = m->as_cells();
  }
  if (auto m = f.optional_member("params")) s.params = read_params(*m);
  if (auto m = f.optional_member("dynamics")) {
    require(*m, 2);
    s.dynamics = read_dynamics(*m);
  }
  if (auto m = f.optional_member("fleet")) {
    require(*m, 3);
    m->reject_unknown_members({"size"}, "unknown field");
    s.fleet = m->member("size").as_int();
  }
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
  if (s.dynamics) j["dynamics"] = dynamics_to_json(*s.dynamics);
  if (s.fleet > 1) j["fleet"] = {{"size", s.fleet}};
  return j;
}

void write_scenario_file(const std::filesystem::path& path, const Scenario& scenario) {
  write_file_atomically(path, to_file_text(scenario_to_json(scenario)));
}

}  // namespace farlab
