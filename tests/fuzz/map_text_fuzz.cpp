// The text map reader (import of a .txt map): FileError, or a map that writes back and reads again
// the same and draws a scenario that writes back as the same map.
#include "sim/field_map.h"
#include "sim/file_error.h"
#include "sim/map_text.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace farlab;
  try {
    const FieldMap map = parse_map_text(fuzz::as_text(data, size), "fuzz.txt");
    fuzz::require(parse_map_text(map_text(map), "written") == map, "a map read writes back the same");
    const Scenario scenario = map_scenario(map, MapFormat::Text, "fuzz.txt", "fuzz");
    fuzz::require(scenario_map(scenario) == map, "the scenario a map draws is that map");
  } catch (const FileError&) {
  }
  return 0;
}
