#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>

#include "app/field_editor.h"
#include "sim/field.h"
#include "sim/scenario.h"

namespace farlab::app {

// The scenario the lab edits: the editor with its undo, the field compiled from it, the file it
// belongs to and whether it changed since it was saved.
class Document {
 public:
  explicit Document(Scenario scenario);

  FieldEditor& editor() { return editor_; }
  const FieldEditor& editor() const { return editor_; }
  const Scenario& scenario() const { return editor_.scenario(); }

  // The scenario compiled; null when it is not valid (problem() says why). Current after sync().
  const std::shared_ptr<const Field>& field() const { return field_; }
  const std::string& problem() const { return problem_; }
  // Compiles the field again after an edit; true when it changed, so that what was flown on the
  // old one can go.
  bool sync();

  // The scenario file; empty for one never saved or opened as a template.
  const std::filesystem::path& path() const { return path_; }
  // Changed since it was opened or last saved.
  bool dirty() const { return editor_.revision() != saved_revision_; }

  // Starts over on a scenario read from `path` (empty: a template or a trajectory's scenario),
  // with no history and nothing unsaved.
  void open(Scenario scenario, std::filesystem::path path);
  // Replaces the scenario as one undo step (a new or random field): it has no file yet.
  void replace(Scenario scenario);
  // Writes the scenario to `path`, which it then belongs to. Throws (naming the path) when it cannot.
  void save(const std::filesystem::path& path);

 private:
  FieldEditor editor_;
  std::shared_ptr<const Field> field_;
  std::uint64_t field_revision_;
  std::string problem_;
  std::filesystem::path path_;
  std::uint64_t saved_revision_;
};

}  // namespace farlab::app
