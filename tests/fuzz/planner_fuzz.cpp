// The planner file reader: FileError or std::invalid_argument, or a planner that acts and
// inspects on its field. The field is the one the file names, when that is a valid scenario,
// so that the fuzzer reaches every planner's load() and not only the scenario check.
#include <stdexcept>

#include "planners/planner_file.h"
#include "planners/registry.h"
#include "sim/episode.h"
#include "sim/field.h"
#include "sim/file_error.h"
#include "sim/json_reader.h"
#include "sim/scenario_file.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace farlab;
  static const PlannerRegistry registry = [] {
    PlannerRegistry r;
    register_builtin_planners(r);
    return r;
  }();
  const std::string_view text = fuzz::as_text(data, size);
  std::shared_ptr<const Field> field;
  try {
    const nlohmann::json document = parse_json_text(text, "fuzz.json");
    field = std::make_shared<const Field>(read_scenario_field(JsonField(document, "fuzz.json").member("scenario")));
  } catch (const FileError&) {
    return 0;
  }
  try {
    const std::unique_ptr<Planner> planner = read_planner_file(fuzz::as_file(text, "planner.json"), field, registry);
    const EpisodeState start = start_episode(*field);
    planner->act(Present(*field, start));
    planner->inspect(start);
  } catch (const FileError&) {
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
