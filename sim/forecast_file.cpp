#include "sim/forecast_file.h"

#include "sim/atomic_write.h"
#include "sim/json_writer.h"
#include "sim/scenario_file.h"

namespace farlab {

using nlohmann::ordered_json;

ordered_json forecast_to_json(const Scenario& scenario, const Forecast& forecast) {
  ordered_json j;
  j["format"] = kForecastFormat;
  j["scenario"] = scenario_to_json(scenario);
  j["from_step"] = forecast.from_step();
  j["from_tick"] = forecast.from_tick();
  j["members"] = forecast.members();
  j["forecast_seed"] = forecast.forecast_seed();
  ordered_json ticks = ordered_json::array(), p_burning = ordered_json::array();
  for (int tick = forecast.from_tick() + 1; tick <= forecast.from_tick() + forecast.ticks(); ++tick) {
    ticks.push_back(tick);
    ordered_json rows = ordered_json::array();
    for (int y = 0; y < scenario.height; ++y) {
      ordered_json row = ordered_json::array();
      for (int x = 0; x < scenario.width; ++x) row.push_back(forecast.p_burning(tick, y * scenario.width + x));
      rows.push_back(std::move(row));
    }
    p_burning.push_back(std::move(rows));
  }
  j["ticks"] = std::move(ticks);
  j["p_burning"] = std::move(p_burning);
  ordered_json pois = ordered_json::array();
  for (int poi = 0; poi < forecast.poi_count(); ++poi) {
    if (!forecast.waiting(poi)) continue;
    ordered_json p_lost = ordered_json::array();
    for (int tick = forecast.from_tick() + 1; tick <= forecast.from_tick() + forecast.ticks(); ++tick)
      p_lost.push_back(forecast.p_lost(poi, tick));
    pois.push_back({{"index", poi}, {"p_lost", std::move(p_lost)}});
  }
  j["pois"] = std::move(pois);
  return j;
}

void write_forecast_file(const std::filesystem::path& path, const Scenario& scenario, const Forecast& forecast) {
  write_file_atomically(path, to_file_text(forecast_to_json(scenario, forecast)));
}

}  // namespace farlab
