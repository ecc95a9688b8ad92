// The scenario reader (read_scenario_file without the disk): FileError or a scenario that
// writes back and reads again the same.
#include "sim/file_error.h"
#include "sim/json_reader.h"
#include "sim/scenario_file.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace farlab;
  try {
    const Scenario scenario = scenario_from_json(parse_json_text(fuzz::as_text(data, size), "fuzz.json"), "fuzz.json");
    const nlohmann::json written = scenario_to_json(scenario);
    fuzz::require(scenario_from_json(written, "written") == scenario, "a scenario read writes back the same");
  } catch (const FileError&) {
  }
  return 0;
}
