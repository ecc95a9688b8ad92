#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "experiment/paper_table4.h"
#include "experiment/result_record.h"
#include "planners/registry.h"
#include "sim/mean_std.h"

namespace farlab::experiment {

// Flights on realisations of the fire never trained on (a row's greedy policies, or the
// clairvoyant ceiling): every flight of every seed.
struct UnseenColumns {
  int flights = 0;
  MeanStd rescued, coverage, lost, safety, energy;  // over all the flights; rescued and lost count PoIs
  int returned = 0;
  // Beside the clairvoyant ceiling on the same realisations (the flights whose ceiling the lines
  // hold): the row's mean rescued over the ceiling's, and the value of foresight, the ceiling's
  // rescued minus the row's, flight by flight.
  std::optional<double> ceiling_share;
  std::optional<MeanStd> foresight;
};

// The clairvoyant ceiling on the unseen realisations of one field and configuration, over every
// seed a row of it flew.
struct CeilingColumns {
  std::string group;  // Table4Row::group()
  std::optional<Configuration> configuration;
  int fleet = 0;  // Table4Row::fleet
  int seeds = 0;
  int exact = 0;  // seeds whose every ceiling flight was proven the best that lands
  UnseenColumns flights;
};

// A row on spreading fire (SPEC section 7): PoIs per flight, means over the seeds.
struct DynamicColumns {
  Dynamics dynamics;  // the row's fire; its seed is each job's
  MeanStd rescued, lost;
  // By the class a PoI had at the start: how many there were, were rescued and were lost.
  std::array<double, kRiskCount> pois_by_start{};
  std::array<MeanStd, kRiskCount> rescued_by_start, lost_by_start;
  // The clairvoyant ceiling on the field's own fire: the row of the oracle's default preset, the
  // best flight that lands, planned with the fire's realisation.
  bool ceiling = false;
  // The ceiling's rescued minus this row's, paired by seed (the seeds both ran); none without it.
  std::optional<MeanStd> oracle_gap;
  std::optional<UnseenColumns> unseen;  // when the experiment flew them (--unseen; not the ceiling's row)
  std::vector<std::pair<std::uint64_t, int>> rescued_by_seed;
};

// A static row beside both optima (SPEC section 12, issue 26): the oracle's `best` flight (the most
// PoIs in the fewest steps, the ceiling of CR and EC) and the best return (its `return` preset).
struct OptimaColumns {
  std::optional<double> energy_of_oracle;  // the row's EC over the oracle best row's, summed on the seeds both ran
  int fields = 0;                          // the row's fields with a best return
  int exact = 0;                           // of them, the best return proven
  double energy_of_best_return = 0;        // the row's EC over the best return's, summed on those fields
  double return_of_best_return = 0;        // the row's return over the best return, summed likewise
  // The field of the lowest return over its best return (of those whose best return is positive).
  std::optional<double> worst_return_of_best_return;
  std::uint64_t worst_seed = 0;
};

// A row on static fields with exact fronts (SPEC section 12): its flights against their fields' fronts.
struct FrontColumns {
  int flights = 0;
  int on_front = 0;           // flights on their field's exact front
  MeanStd hypervolume_ratio;  // over the flights whose front spans a volume
  int ratio_flights = 0;      // those flights
};

// A fleet's row (SPEC section 10): per flight, over the seeds.
struct FleetColumns {
  MeanStd rescued, lost;  // PoIs
  MeanStd makespan;       // joint steps until the last UAV is done
  MeanStd landed;         // UAVs
};

// One row of Table IV: a planner (with one preset) on one configuration, over its seeds.
struct Table4Row {
  std::string preset;                          // the scenario preset; empty for a scenario file
  std::optional<Configuration> configuration;  // preset rows
  std::string scenario_file;                   // scenario-file rows
  std::string planner;
  std::string planner_preset;
  bool fresh_fire = false;  // trained on a fresh fire every episode
  bool shield = true;       // flown through the way-home shield (--no-shield: false)
  int fleet = 0;            // the fleet's size (--fleet); 0: the lone UAV
  int seeds = 0;
  MeanStd energy, safety, coverage;           // EC, SR, CR
  int returned = 0;                           // seeds whose UAV landed back on the base
  std::optional<int> exact;                   // seeds whose route was proven best, for a planner that says (the oracle)
  std::optional<PaperRow> paper;              // the paper's Table IV, beside the qlearning rows
  std::optional<DynamicColumns> dynamic;      // the row's fields spread their fire
  std::optional<OptimaColumns> optima;        // static rows whose lines hold the best return
  std::optional<FrontColumns> front;          // every seed's field had an exact front
  std::optional<FleetColumns> fleet_columns;  // a fleet's row

  // The preset as the tables name it: "tuned", "tuned, fresh fires", "tuned, no shield", "tuned, fleet of 2";
  // without the fleet, as the fleet table names its rows.
  std::string preset_label(bool with_fleet = true) const {
    return planner_preset + (fresh_fire ? ", fresh fires" : "") + (shield ? "" : ", no shield") +
           (with_fleet && fleet > 0 ? ", fleet of " + std::to_string(fleet) : "");
  }

  // The row's field: "forest8" or the scenario file.
  const std::string& group() const { return preset.empty() ? scenario_file : preset; }
};

// Table IV's rows from finished jobs, whatever the order of the lines: presets by size, then
// scenario files by name; configurations hardest first; planners and their presets in the
// registry's order (the paper's: qlearning, ddqn, a2c, ga, then the oracle), others by name.
// Means are summed in seed order, so the table is the same bit for bit whatever order the jobs
// finished in.
struct Table4 {
  std::vector<Table4Row> rows;
  std::vector<std::string> programs;  // the programs that wrote the lines, e.g. "farlab-headless 0.1.0"
  std::size_t jobs = 0;
  std::vector<CeilingColumns> ceilings;  // on unseen fires, in the order of the rows' fields
};
Table4 make_table4(std::span<const ResultRecord> records, const PlannerRegistry& registry);

// Table IV in Markdown, in the paper's layout (Environment, PoI / fires / obstacles, EC, SR, CR)
// with a row per planner and preset, the paper's numbers beside the qlearning rows and the
// oracle's rows marked as the ceiling; then, where the lines hold the best return, each row against
// both optima (EC over the oracle's and over the best return's, return over the best return, the
// worst field). Nothing in it depends on timing.
std::string table4_markdown(const Table4& table);
// The same rows as CSV, numbers in full precision, one header line; a last column `fleet` when
// some row is a fleet's.
std::string table4_csv(const Table4& table);

// The fleets' rows as Markdown (SPEC section 10): a line per field, planner and preset with, per
// fleet size, the PoIs rescued and lost, the makespan, EC and the UAVs landed. Empty when no row
// is a fleet's.
std::string fleet_markdown(const Table4& table);
// The fleets' rows as CSV, a line per row, numbers in full precision; empty when none.
std::string fleet_csv(const Table4& table);

// The dynamic rows as Markdown. First, where flown, the policies on fires they never saw: PoIs
// rescued and lost, flights landed, the share of the clairvoyant ceiling on the same realisations
// and the value of foresight, then CR, SR and EC, with the ceiling's row under each field's. Then
// each policy on its own fire: PoIs rescued and lost (by the class they had at the start), CR, SR,
// EC, and the gap to the clairvoyant ceiling. Empty when no row is dynamic.
std::string dynamic_markdown(const Table4& table);

// The rows with fronts as Markdown: per planner and row, the share of flights on their field's
// exact front and the mean hypervolume ratio. Empty when no row has fronts.
std::string front_markdown(const Table4& table);

// A row's planner as the tables and figures name it: on spreading fire the oracle's default
// preset is the "oracle (clairvoyant ceiling)"; otherwise the planner's name.
std::string planner_label(const Table4Row& row);

// Whether the table shows several presets of this planner (then rows and bars name the preset).
bool several_presets(const Table4& table, const std::string& planner);

}  // namespace farlab::experiment
