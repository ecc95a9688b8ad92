#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <span>
#include <string>
#include <string_view>

#include "planners/front/flight_placement.h"
#include "sim/scenario.h"

namespace farlab {

inline constexpr std::string_view kFrontFormat = "farlab-front/1";

// A flight given to be placed on the front, as the file names it.
struct PlacedFlight {
  std::string trajectory;  // the trajectory file
  std::string planner;
  FlightPlacement placement;
};

// The front file (SPEC section 12): the scenario embedded, whether the front is exact, the
// objectives, the reference point and the front's hypervolume, its points (CR descending, then
// EC descending) each with one flight's actions, and each placed flight's point and standing.
nlohmann::ordered_json front_to_json(const Scenario& scenario, const ExactFront& front, const FrontSpace& space,
                                     double front_volume, std::span<const PlacedFlight> flights);
// Writes a front file atomically; std::system_error on I/O failure.
void write_front_file(const std::filesystem::path& path, const Scenario& scenario, const ExactFront& front,
                      const FrontSpace& space, double front_volume, std::span<const PlacedFlight> flights);

}  // namespace farlab
