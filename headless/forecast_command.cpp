#include <fmt/format.h>

#include <memory>

#include "headless/command.h"
#include "headless/episode_input.h"
#include "headless/forecast_flags.h"
#include "headless/numeric_flags.h"
#include "headless/output_path.h"
#include "sim/forecast_file.h"

namespace farlab::headless {

namespace {

struct ForecastOptions {
  std::string scenario;
  std::string trajectory;
  int step = -1;  // -1: not given
  ForecastRequest request;
  std::string output;
};

int run_forecast(const ForecastOptions& o) {
  if (o.step >= 0 && o.trajectory.empty())
    throw UsageError(fmt::format("--step {}: counts steps of a trajectory: give --trajectory FILE", o.step));
  check_output_path("--output", o.output);
  const EpisodeInput in = read_episode_input(o.scenario, o.trajectory);
  if (!in.field->dynamic())
    throw UsageError("forecast needs a spreading fire: the scenario has no dynamics (SPEC section 7)");
  const int steps = in.episode.steps();
  if (o.step > steps) throw UsageError(fmt::format("--step {}: {} has {} steps", o.step, o.trajectory, steps));
  const Present present(*in.field, in.episode.states[o.step >= 0 ? o.step : steps]);
  write_forecast_file(o.output, in.field->scenario(), forecast_fire(present, o.request));
  return 0;
}

}  // namespace

void add_forecast_command(CLI::App& app, CommandRun& run) {
  auto o = std::make_shared<ForecastOptions>();
  CLI::App* sub = app.add_subcommand(
      "forecast",
      "Forecast a spreading fire from the present of a scenario or a trajectory (SPEC section 11): N members "
      "continue the fire of now; writes farlab-forecast/1 with per tick the share of members in which each cell "
      "burns and each waiting PoI is lost");
  sub->add_option("--scenario", o->scenario,
                  "scenario file (farlab-scenario/2 with dynamics): forecast from its start");
  sub->add_option("--trajectory", o->trajectory,
                  "trajectory file (farlab-trajectory/2); carries its scenario, so --scenario may be left out");
  add_number_flag(*sub, "--step", o->step,
                  "forecast from the episode of --trajectory as it is after this many steps (default: its last step)",
                  IntegerRange<int>{0});
  add_forecast_flags(*sub, o->request);
  sub->add_option("-o,--output", o->output, "forecast file to write (JSON)")->required();
  sub->callback([o, &run] { run = [o] { return run_forecast(*o); }; });
}

}  // namespace farlab::headless
