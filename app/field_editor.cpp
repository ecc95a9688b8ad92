#include "app/field_editor.h"

#include <algorithm>
#include <array>
#include <utility>

namespace farlab::app {

namespace {

// Memory stays small (a scenario is a few cell lists) while a long session keeps its history.
constexpr std::size_t kUndoDepth = 500;

constexpr std::array<std::string_view, std::size(kTools)> kToolNames = {"fire", "obstacle", "poi",
                                                                        "base", "no_fly",   "erase"};

bool remove_cell(std::vector<Cell>& cells, Cell cell) {
  const auto it = std::find(cells.begin(), cells.end(), cell);
  if (it == cells.end()) return false;
  cells.erase(it);
  return true;
}

void clear_cell(Scenario& s, Cell cell) {
  remove_cell(s.fires, cell);
  remove_cell(s.obstacles, cell);
  remove_cell(s.pois, cell);
  remove_cell(s.no_fly, cell);
}

}  // namespace

std::string_view to_string(Tool tool) { return kToolNames[static_cast<std::size_t>(tool)]; }

std::optional<Tool> tool_from_string(std::string_view name) {
  for (Tool tool : kTools) {
    if (to_string(tool) == name) return tool;
  }
  return std::nullopt;
}

CellContent content_at(const Scenario& s, Cell cell) {
  const auto holds = [cell](const std::vector<Cell>& cells) {
    return std::find(cells.begin(), cells.end(), cell) != cells.end();
  };
  if (s.base == cell) return CellContent::Base;
  if (holds(s.fires)) return CellContent::Fire;
  if (holds(s.obstacles)) return CellContent::Obstacle;
  if (holds(s.pois)) return CellContent::Poi;
  if (holds(s.no_fly)) return CellContent::NoFly;
  return CellContent::Free;
}

FieldEditor::FieldEditor(Scenario scenario) : scenario_(std::move(scenario)) {}

bool FieldEditor::paint(Cell cell, Tool tool) {
  if (cell.x < 0 || cell.y < 0 || cell.x >= scenario_.width || cell.y >= scenario_.height) return false;
  const CellContent before = content_at(scenario_, cell);
  if (before == CellContent::Base) return false;
  const CellContent wanted = tool == Tool::Fire       ? CellContent::Fire
                             : tool == Tool::Obstacle ? CellContent::Obstacle
                             : tool == Tool::Poi      ? CellContent::Poi
                             : tool == Tool::Base     ? CellContent::Base
                             : tool == Tool::NoFly    ? CellContent::NoFly
                                                      : CellContent::Free;
  if (before == wanted) return false;
  if (wanted == CellContent::Poi && before != CellContent::Poi && static_cast<int>(scenario_.pois.size()) >= kMaxPois) {
    return false;
  }
  Scenario next = scenario_;
  clear_cell(next, cell);
  switch (wanted) {
    case CellContent::Fire: next.fires.push_back(cell); break;
    case CellContent::Obstacle: next.obstacles.push_back(cell); break;
    case CellContent::Poi: next.pois.push_back(cell); break;
    case CellContent::Base: next.base = cell; break;
    case CellContent::NoFly: next.no_fly.push_back(cell); break;
    case CellContent::Free: break;
  }
  stroke_to(std::move(next));
  return true;
}

bool FieldEditor::set_dynamics(const std::optional<Dynamics>& dynamics) {
  if (scenario_.dynamics == dynamics) return false;
  Scenario next = scenario_;
  next.dynamics = dynamics;
  stroke_to(std::move(next));
  return true;
}

void FieldEditor::stroke_to(Scenario next) {
  if (!stroke_open_) {
    undo_.push_back(scenario_);
    if (undo_.size() > kUndoDepth) undo_.erase(undo_.begin());
    redo_.clear();
    stroke_open_ = true;
  }
  scenario_ = std::move(next);
  changed();
}

void FieldEditor::end_stroke() { stroke_open_ = false; }

void FieldEditor::replace(Scenario scenario) {
  end_stroke();
  if (scenario == scenario_) return;
  undo_.push_back(std::exchange(scenario_, std::move(scenario)));
  if (undo_.size() > kUndoDepth) undo_.erase(undo_.begin());
  redo_.clear();
  changed();
}

void FieldEditor::reset(Scenario scenario) {
  end_stroke();
  scenario_ = std::move(scenario);
  undo_.clear();
  redo_.clear();
  changed();
}

void FieldEditor::set_params(const Params& params) {
  Scenario next = scenario_;
  next.params = params;
  replace(std::move(next));
}

void FieldEditor::set_name(std::string name) {
  Scenario next = scenario_;
  next.name = std::move(name);
  replace(std::move(next));
}

bool FieldEditor::set_fleet(int size) {
  size = std::clamp(size, 1, kMaxFleet);
  if (size == scenario_.fleet) return false;
  Scenario next = scenario_;
  next.fleet = size;
  replace(std::move(next));
  return true;
}

void FieldEditor::undo() {
  end_stroke();
  if (undo_.empty()) return;
  redo_.push_back(std::exchange(scenario_, std::move(undo_.back())));
  undo_.pop_back();
  changed();
}

void FieldEditor::redo() {
  end_stroke();
  if (redo_.empty()) return;
  undo_.push_back(std::exchange(scenario_, std::move(redo_.back())));
  redo_.pop_back();
  changed();
}

bool FieldEditor::valid() const { return !find_scenario_problem(scenario_).has_value(); }

const std::vector<FieldIssue>& FieldEditor::issues() const {
  if (checked_revision_ != revision_) {
    issues_ = valid() ? check_field(scenario_) : std::vector<FieldIssue>{};
    checked_revision_ = revision_;
  }
  return issues_;
}

void FieldEditor::changed() { ++revision_; }

}  // namespace farlab::app
