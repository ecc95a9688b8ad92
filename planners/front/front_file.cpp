#include "planners/front/front_file.h"

#include "planners/flight_letters.h"
#include "sim/atomic_write.h"
#include "sim/json_writer.h"
#include "sim/scenario_file.h"

namespace farlab {

namespace {

using nlohmann::ordered_json;

ordered_json point_json(const ObjectivePoint& p) {
  ordered_json j;
  j["coverage"] = p.coverage;
  j["energy"] = p.energy;
  const auto hr = p.hr_first();
  j["hr_first"] = hr ? ordered_json(*hr) : ordered_json(nullptr);
  j["visited"] = p.visited;
  j["steps"] = p.steps;
  return j;
}

}  // namespace

ordered_json front_to_json(const Scenario& scenario, const ExactFront& front, const FrontSpace& space,
                           double front_volume, std::span<const PlacedFlight> flights) {
  ordered_json j;
  j["format"] = kFrontFormat;
  j["scenario"] = scenario_to_json(scenario);
  j["exact"] = true;
  j["objectives"] = space.hr_objective ? ordered_json::array({"coverage", "energy", "hr_first"})
                                       : ordered_json::array({"coverage", "energy"});
  ordered_json reference = {{"coverage", 0.0}, {"energy", 0.0}};
  if (space.hr_objective) reference["hr_first"] = space.hr_reference;
  j["reference_point"] = std::move(reference);
  j["hypervolume"] = front_volume;
  ordered_json points = ordered_json::array();
  for (const FrontPoint& f : front.points) {
    ordered_json p = point_json(f.point);
    p["actions"] = flight_letters(f.actions);
    points.push_back(std::move(p));
  }
  j["points"] = std::move(points);
  ordered_json placed = ordered_json::array();
  for (const PlacedFlight& f : flights) {
    ordered_json p;
    p["trajectory"] = f.trajectory;
    p["planner"] = f.planner;
    p.update(point_json(f.placement.point));
    p["returned"] = f.placement.point.returned;
    p["standing"] = standing_name(f.placement.standing);
    p["hypervolume"] = f.placement.hypervolume;
    p["hypervolume_ratio"] =
        f.placement.hypervolume_ratio ? ordered_json(*f.placement.hypervolume_ratio) : ordered_json(nullptr);
    placed.push_back(std::move(p));
  }
  j["flights"] = std::move(placed);
  return j;
}

void write_front_file(const std::filesystem::path& path, const Scenario& scenario, const ExactFront& front,
                      const FrontSpace& space, double front_volume, std::span<const PlacedFlight> flights) {
  write_file_atomically(path, to_file_text(front_to_json(scenario, front, space, front_volume, flights)));
}

}  // namespace farlab
