// The window's settings reader: never throws (a bad file gives the defaults and a warning), and
// the settings it returns save and load back the same.
#include "app/settings.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace farlab;
  std::string warning;
  const app::Settings settings =
      app::load_settings(fuzz::as_file(fuzz::as_text(data, size), "settings.json"), &warning);
  const std::filesystem::path saved = fuzz::as_file({}, "saved.json");
  app::save_settings(saved, settings);
  fuzz::require(app::load_settings(saved, &warning) == settings && warning.empty(),
                "settings saved load back the same");
  return 0;
}
