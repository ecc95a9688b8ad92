#include <fmt/format.h>

#include <memory>
#include <string>

#include "headless/command.h"
#include "headless/output_path.h"
#include "render/map_file.h"
#include "sim/field_check.h"
#include "sim/json_reader.h"
#include "sim/scenario_file.h"

namespace farlab::headless {

namespace {

struct ImportOptions {
  std::string map;
  std::string output;
  std::string name;
  std::string params;
};

// The imported scenario with --params' entries (a JSON object, e.g. '{"CE": 12}') read as a
// scenario file reads its params, so a bad entry gets the same one-line message.
Scenario with_params(const Scenario& s, const std::string& params) {
  if (params.empty()) return s;
  nlohmann::json json = nlohmann::json::parse(scenario_to_json(s).dump());
  json["params"] = parse_json_text(params, "--params");
  return scenario_from_json(json, "--params");
}

int run_import(const ImportOptions& o) {
  render::map_file_format(o.map);
  check_output_path("--output", o.output);
  const Scenario s = with_params(render::read_map_file(o.map, o.name), o.params);
  for (const FieldIssue& issue : check_field(s)) fmt::print(stderr, "farlab-headless: warning: {}\n", issue.message);
  write_scenario_file(o.output, s);
  return 0;
}

struct ExportOptions {
  std::string scenario;
  std::string output;
};

int run_export(const ExportOptions& o) {
  render::map_file_format(o.output);
  check_output_path("--output", o.output);
  render::write_map_file(o.output, read_scenario_file(o.scenario));
  return 0;
}

}  // namespace

void add_map_commands(CLI::App& app, CommandRun& run) {
  auto i = std::make_shared<ImportOptions>();
  CLI::App* import = app.add_subcommand("import", "Make a scenario from a text or PNG map (SPEC section 8)");
  import->add_option("map", i->map, "map file: .txt (one character a cell: . F # P B X) or .png (one pixel a cell)")
      ->required();
  import->add_option("-o,--output", i->output, "scenario file to write")->required();
  import->add_option("--name", i->name, "scenario name (default: the map file's name without extension)");
  import->add_option("--params", i->params, "parameters as a JSON object, e.g. '{\"CE\": 12}' (default: SPEC's)");
  import->callback([i, &run] { run = [i] { return run_import(*i);
};
}  // namespace farlab::headless
);

auto e = std::make_shared<ExportOptions>();
CLI::App* exp = app.add_subcommand("export", "Write a scenario's field as a text or PNG map (SPEC section 8)");
exp->add_option("scenario", e->scenario, "scenario file")->required();
exp->add_option("-o,--output", e->output, "map file to write: .txt or .png")->required();
exp->callback([e, &run] { run = [e] { return run_export(*e); }; });
}

}  // namespace farlab::headless
