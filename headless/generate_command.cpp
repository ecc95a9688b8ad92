#include <fmt/format.h>

#include <iostream>
#include <memory>
#include <optional>
#include <string_view>

#include "headless/command.h"
#include "headless/dynamics_flags.h"
#include "headless/numeric_flags.h"
#include "headless/output_path.h"
#include "render/map_file.h"
#include "sim/field_check.h"
#include "sim/generation.h"
#include "sim/json_writer.h"
#include "sim/scenario_file.h"

namespace farlab::headless {

namespace {

struct GenerateOptions {
  std::string preset;
  std::optional<std::string> size;  // given empty is not the same as not given
  std::optional<int> pois, fires, obstacles;
  std::uint64_t seed = 0;
  std::string name;
  std::string shape;
  std::string output;
  DynamicsRequest dynamics;
  int fleet = 1;
};

// With `shaped`, the preset gives the counts only.
GenerationRequest preset_request(const GenerateOptions& o, bool shaped = false) {
  const Preset* preset = find_preset(o.preset);
  if (!preset) throw UsageError(fmt::format("--preset {}: unknown preset ({})", o.preset, preset_names()));
  if (o.size || o.fires || o.obstacles)
    throw UsageError(shaped ? "--preset sets the fires and obstacles: drop --fires and --obstacles"
                            : "--preset sets the size, fires and obstacles: drop --size, --fires and --obstacles");
  const int pois = o.pois.value_or(preset->configurations.front().pois);
  const auto row = find_configuration(*preset, pois);
  if (!row)
    throw UsageError(
        fmt::format("--pois {}: {} has configurations with {} PoIs", pois, o.preset, preset_poi_counts(*preset)));
  GenerationRequest r;
  r.width = r.height = preset->side;
  r.counts = *row;
  r.seed = o.seed;
  r.name = o.name.empty() ? fmt::format("{}-{}-{}-{}-s{}", preset->name, row->pois, row->fires, row->obstacles, o.seed)
                          : o.name;
  return r;
}

// Counts from --pois, --fires and --obstacles, which `flag` needs.
GenerationRequest counted_request(const GenerateOptions& o, std::string_view flag) {
  if (!o.pois) throw UsageError(fmt::format("{} needs --pois", flag));
  GenerationRequest r;
  r.counts = {*o.pois, o.fires.value_or(0), o.obstacles.value_or(0)};
  r.seed = o.seed;
  r.name = o.name;
  return r;
}

// --size WIDTHxHEIGHT, each side one a field may have.
GenerationRequest sized_request(const GenerateOptions& o) {
  const std::string& size = *o.size;
  const std::size_t x = size.find('x');
  if (x == std::string::npos) throw UsageError(fmt::format("--size {}: expected WIDTHxHEIGHT, e.g. 10x7", size));
  constexpr IntegerRange<int> sides{kMinFieldSide, kMaxFieldSide};
  const auto side = [&](std::string_view text, std::string_view which) {
    if (const auto v = read_number(text, sides)) return *v;
    throw UsageError(fmt::format("--size {}: the {} must be {}", size, which, accepted_numbers(sides)));
  };
  const int width = side(std::string_view(size).substr(0, x), "width");
  const int height = side(std::string_view(size).substr(x + 1), "height");
  GenerationRequest r = counted_request(o, "--size");
  r.width = width;
  r.height = height;
  return r;
}

// The field's size, base and no-fly cells from a map (its fires, obstacles and PoIs are not
// used): the shape a preset's or the flags' counts are drawn inside.
GenerationRequest shaped_request(const GenerateOptions& o) {
  if (o.size) throw UsageError("--shape sets the size: drop --size");
  GenerationRequest r = o.preset.empty() ? counted_request(o, "--shape") : preset_request(o, true);
  const Scenario shape = render::read_map_file(o.shape);
  r.width = shape.width;
  r.height = shape.height;
  r.base = shape.base;
  r.no_fly = shape.no_fly;
  if (o.name.empty())
    r.name = fmt::format("{}-{}-{}-{}-s{}", shape.name, r.counts.pois, r.counts.fires, r.counts.obstacles, o.seed);
  return r;
}

int run_generate(const GenerateOptions& o) {
  if (o.preset.empty() && !o.size && o.shape.empty()) throw UsageError("give --preset NAME, --size WxH or --shape MAP");
  const bool to_stdout = o.output.empty() || o.output == "-";
  if (!to_stdout) check_output_path("--output", o.output);
  Scenario s = generate_scenario(!o.shape.empty()   ? shaped_request(o)
                                 : o.preset.empty() ? sized_request(o)
                                                    : preset_request(o));
  s.dynamics = flagged_dynamics(o.dynamics, o.seed);
  s.fleet = o.fleet;
  if (auto problem = find_scenario_problem(s))
    throw UsageError(fmt::format("{}: {}", problem->field, problem->message));
  for (const FieldIssue& issue : check_field(s)) fmt::print(stderr, "farlab-headless: warning: {}\n", issue.message);
  if (to_stdout)
    std::cout << to_file_text(scenario_to_json(s));
  else
    write_scenario_file(o.output, s);
  return 0;
}

}  // namespace

void add_generate_command(CLI::App& app, CommandRun& run) {
  auto o = std::make_shared<GenerateOptions>();
  CLI::App* sub = app.add_subcommand("generate", "Draw a random scenario from a seed (SPEC section 1)");
  sub->add_option("--preset", o->preset, "forest8, forest10 or forest12: size, fires and obstacles from its table row");
  sub->add_option("--size", o->size, "WIDTHxHEIGHT of any other field, 2..64 each");
  add_number_flag(*sub, "--pois", o->pois, "number of PoIs (with --preset: selects the row; default its first)",
                  kPoiCounts);
  add_number_flag(*sub, "--fires", o->fires, "number of fire sources (with --size; default 0)", kCellCounts);
  add_number_flag(*sub, "--obstacles", o->obstacles, "number of obstacles (with --size; default 0)", kCellCounts);
  sub->add_option("--shape", o->shape,
                  "text or PNG map (SPEC section 8) whose size, base and no-fly cells the field takes; the counts "
                  "come from --preset's row or --pois, --fires, --obstacles");
  add_number_flag(*sub, "--seed", o->seed, "random seed (default 0)", kSeeds);
  sub->add_option("--name", o->name, "scenario name (default from the preset, counts and seed)");
  sub->add_option("-o,--output", o->output, "scenario file to write (default: standard output)");
  add_dynamics_flags(*sub, o->dynamics, "the fire's realisation (default: --seed)");
  add_number_flag(*sub, "--fleet", o->fleet,
                  "UAVs flying from the base (SPEC section 10; default 1); more than one writes farlab-scenario/3",
                  IntegerRange<int>{1, kMaxFleet});
  sub->callback([o, &run] { run = [o] { return run_generate(*o); }; });
}

}  // namespace farlab::headless
