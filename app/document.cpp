#include "app/document.h"

#include <exception>
#include <utility>

#include "sim/scenario_file.h"

namespace farlab::app {

Document::Document(Scenario scenario)
    : editor_(std::move(scenario)), field_revision_(~editor_.revision()), saved_revision_(editor_.revision()) {
  sync();
}

bool Document::sync() {
  if (field_revision_ == editor_.revision()) return false;
  field_revision_ = editor_.revision();
  try {
    field_ = std::make_shared<const Field>(editor_.scenario());
    problem_.clear();
  } catch (const std::exception& e) {
    field_.reset();
    problem_ = e.what();
  }
  return true;
}

void Document::open(Scenario scenario, std::filesystem::path path) {
  editor_.reset(std::move(scenario));
  path_ = std::move(path);
  saved_revision_ = editor_.revision();
}

void Document::replace(Scenario scenario) {
  editor_.replace(std::move(scenario));
  path_.clear();
}

void Document::save(const std::filesystem::path& path) {
  write_scenario_file(path, editor_.scenario());
  path_ = path;
  saved_revision_ = editor_.revision();
}

}  // namespace farlab::app
