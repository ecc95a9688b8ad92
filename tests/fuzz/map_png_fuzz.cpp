// The PNG map reader (import of a .png map, stb_image's decoder behind it): FileError, or a map
// that encodes back and decodes again the same and draws a scenario that is that map.
#include "render/map_file.h"
#include "sim/field_map.h"
#include "sim/file_error.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace farlab;
  try {
    const FieldMap map = render::decode_map_png(fuzz::as_text(data, size), "fuzz.png");
    fuzz::require(render::decode_map_png(render::encode_map_png(map), "written") == map,
                  "a map read encodes back the same");
    const Scenario scenario = map_scenario(map, MapFormat::Png, "fuzz.png", "fuzz");
    fuzz::require(scenario_map(scenario) == map, "the scenario a map draws is that map");
  } catch (const FileError&) {
  }
  return 0;
}
