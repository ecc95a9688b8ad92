#pragma once

#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

#include "sim/field_check.h"
#include "sim/scenario.h"

namespace farlab::app {

// What a click or drag paints.
// NoFly marks a cell outside the area the UAV may fly (SPEC section 8).
enum class Tool : std::uint8_t { Fire, Obstacle, Poi, Base, NoFly, Erase };
inline constexpr Tool kTools[] = {Tool::Fire, Tool::Obstacle, Tool::Poi, Tool::Base, Tool::NoFly, Tool::Erase};
std::string_view to_string(Tool tool);
std::optional<Tool> tool_from_string(std::string_view name);

// What a cell of a scenario holds.
enum class CellContent : std::uint8_t { Free, Fire, Obstacle, Poi, Base, NoFly };
CellContent content_at(const Scenario& scenario, Cell cell);

// The scenario being painted, with undo and redo. A drag is one stroke and one undo step;
// replacing the whole scenario (new, random, open, parameters) is one too. Every change
// bumps the revision, by which the window knows to rebuild its field and rerun the check.
class FieldEditor {
 public:
  explicit FieldEditor(Scenario scenario);

  const Scenario& scenario() const { return scenario_; }
  std::uint64_t revision() const { return revision_; }

  // Paints `cell` with `tool` as part of the current stroke (one is begun if none is open).
  // A cell holds one thing: painting replaces what was there. The base cannot be painted
  // over or erased, only moved with the base tool. Returns whether anything changed.
  bool paint(Cell cell, Tool tool);
  // Closes the current stroke: the next paint() begins a new undo step.
  void end_stroke();

  // Replaces the scenario as one undo step (a new field, a random one, new parameters).
  void replace(Scenario scenario);
  // Starts over on a scenario with no history (a file opened).
  void reset(Scenario scenario);
  void set_params(const Params& params);
  void set_name(std::string name);
  // Sets the UAVs flying from the base (SPEC section 10), clamped to 1..kMaxFleet, as one undo
  // step. Returns whether it changed.
  bool set_fleet(int size);
  // Sets the spreading fire (none: a static field) as part of the current stroke, so that a
  // slider dragged is one undo step: end_stroke() when it is let go. Returns whether it changed.
  bool set_dynamics(const std::optional<Dynamics>& dynamics);

  bool can_undo() const { return !undo_.empty(); }
  bool can_redo() const { return !redo_.empty(); }
  void undo();
  void redo();

  // The field check (sim/field_check.h) of the current scenario, rerun only after a change.
  const std::vector<FieldIssue>& issues() const;
  // Whether the scenario is valid at all (a scenario made here always is; a replaced one may not).
  bool valid() const;

 private:
  void changed();
  // Makes `next` the scenario as part of the current stroke (begun if none is open).
  void stroke_to(Scenario next);

  Scenario scenario_;
  std::vector<Scenario> undo_;
  std::vector<Scenario> redo_;
  bool stroke_open_ = false;
  std::uint64_t revision_ = 0;
  mutable std::uint64_t checked_revision_ = ~std::uint64_t{0};
  mutable std::vector<FieldIssue> issues_;
};

}  // namespace farlab::app
