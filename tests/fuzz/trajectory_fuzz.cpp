// The trajectory reader (read_any_trajectory_file without the disk): FileError or a trajectory, a
// lone UAV's or a fleet's, that writes back and reads again the same, and that `evaluate` can
// replay and compare.
#include <variant>

#include "sim/field.h"
#include "sim/file_error.h"
#include "sim/json_reader.h"
#include "sim/trajectory.h"
#include "sim/trajectory_file.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace farlab;
  try {
    const AnyTrajectory read =
        any_trajectory_from_json(parse_json_text(fuzz::as_text(data, size), "fuzz.json"), "fuzz.json");
    std::visit(
        [](const auto& trajectory) {
          const nlohmann::json written = trajectory_to_json(trajectory);
          fuzz::require(any_trajectory_from_json(written, "written") == AnyTrajectory(trajectory),
                        "a trajectory read writes back the same");
          const Field field(trajectory.scenario);
          trajectory_disagreements(trajectory, replay_trajectory(field, trajectory));
        },
        read);
  } catch (const FileError&) {
  }
  return 0;
}
