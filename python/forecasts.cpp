#include <fmt/format.h>
#include <pybind11/numpy.h>

#include <algorithm>
#include <vector>

#include "python/bindings.h"
#include "python/env.h"
#include "python/python_values.h"
#include "sim/fire_timeline.h"
#include "sim/forecast.h"
#include "sim/largest_forecast.h"

namespace farlab::python {

namespace {

// The forecast as SPEC section 11's file holds it, the nested lists made arrays: p_burning
// (ticks, height, width) for the ticks `ticks`, p_lost (waiting PoIs, ticks) for the PoIs `pois`.
py::dict forecast_dict(const Field& field, const Forecast& f) {
  const int ticks = f.ticks(), from = f.from_tick(), w = field.width(), h = field.height();
  py::array_t<int> tick_numbers(ticks);
  py::array_t<double> p_burning({ticks, h, w});
  auto burning = p_burning.mutable_unchecked<3>();
  for (int i = 0; i < ticks; ++i) {
    tick_numbers.mutable_at(i) = from + 1 + i;
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) burning(i, y, x) = f.p_burning(from + 1 + i, y * w + x);
  }
  std::vector<int> waiting;
  for (int poi = 0; poi < f.poi_count(); ++poi)
    if (f.waiting(poi)) waiting.push_back(poi);
  const auto count = static_cast<py::ssize_t>(waiting.size());
  py::array_t<int> pois(count);
  py::array_t<double> p_lost({count, static_cast<py::ssize_t>(ticks)});
  auto lost = p_lost.mutable_unchecked<2>();
  for (py::ssize_t k = 0; k < count; ++k) {
    pois.mutable_at(k) = waiting[k];
    for (int i = 0; i < ticks; ++i) lost(k, i) = f.p_lost(waiting[k], from + 1 + i);
  }
  // -1 where fewer than half the members burn the cell by the horizon: NumPy has no int infinity.
  py::array_t<int> median({h, w});
  auto m = median.mutable_unchecked<2>();
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const int t = f.median_ignition(y * w + x);
      m(y, x) = t == kNeverBurns ? -1 : t;
    }
  py::dict out;
  out["from_step"] = f.from_step();
  out["from_tick"] = from;
  out["members"] = f.members();
  out["forecast_seed"] = f.forecast_seed();
  out["ticks"] = tick_numbers;
  out["p_burning"] = p_burning;
  out["pois"] = pois;
  out["p_lost"] = p_lost;
  out["median_ignition"] = median;
  return out;
}

void check_spreading(const Field& field) {
  if (!field.dynamic())
    throw py::value_error(
        "env_or_scenario: the field's fire does not spread (its scenario has no dynamics): nothing to forecast");
}

}  // namespace

// Every argument is a handle, checked by python_values.h's converters; the public signature,
// defaults and documentation are farlab/forecasts.py's.
void bind_forecasts(py::module_& m) {
  m.def("forecast", [](py::handle env_or_scenario, py::handle members, py::handle ticks, py::handle seed) {
    const ForecastRequest request{int_argument(members, "members", 1, kMostForecastMembers),
                                  int_argument(ticks, "ticks", 1, kMostForecastTicks), seed_argument(seed)};
    if (py::isinstance<Env>(env_or_scenario)) {
      const Env& env = env_or_scenario.cast<const Env&>();
      check_spreading(env.field());
      return forecast_dict(env.field(), forecast_fire(Present(env.field(), env.state()), request));
    }
    if (!is_path(env_or_scenario) && !py::isinstance<py::dict>(env_or_scenario))
      throw py::type_error(
          fmt::format("env_or_scenario: expected a farlab.Env, a scenario (a dict) or a scenario file's path, got {}",
                      type_name(env_or_scenario)));
    const Field field(scenario_argument(env_or_scenario));
    check_spreading(field);
    return forecast_dict(field, forecast_fire(Present(field, start_episode(field)), request));
  });
}

}  // namespace farlab::python
