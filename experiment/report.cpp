#include "experiment/report.h"

#include <fmt/format.h>

#include <stdexcept>

#include "experiment/results_log.h"
#include "sim/atomic_write.h"

namespace farlab::experiment {

ReportOutcome write_report(const std::filesystem::path& folder, const PlannerRegistry& registry,
                           const FigurePainter& paint) {
  const std::filesystem::path results = folder / "results.jsonl";
  if (!std::filesystem::is_regular_file(results))
    throw std::invalid_argument(fmt::format("{}: no results.jsonl (not an experiment folder?)", folder.string()));
  const ResultsLog log = read_results_log(results);
  ReportOutcome out;
  out.warnings = log.warnings;
  if (log.records.empty()) throw std::invalid_argument(fmt::format("{}: no finished job yet", results.string()));
  out.table = make_table4(log.records, registry);
  write_file_atomically(folder / "table4.md", table4_markdown(out.table));
  out.files.push_back(folder / "table4.md");
  write_file_atomically(folder / "table4.csv", table4_csv(out.table));
  out.files.push_back(folder / "table4.csv");
  if (const std::string dynamic = dynamic_markdown(out.table); !dynamic.empty()) {
    write_file_atomically(folder / "dynamic.md", dynamic);
    out.files.push_back(folder / "dynamic.md");
  }
  if (const std::string front = front_markdown(out.table); !front.empty()) {
    write_file_atomically(folder / "front.md", front);
    out.files.push_back(folder / "front.md");
  }
  if (const std::string fleet = fleet_markdown(out.table); !fleet.empty()) {
    write_file_atomically(folder / "fleet.md", fleet);
    out.files.push_back(folder / "fleet.md");
    write_file_atomically(folder / "fleet.csv", fleet_csv(out.table));
    out.files.push_back(folder / "fleet.csv");
  }
  if (paint)
    for (const ResultFigure& figure : result_figures(out.table)) {
      paint(folder / figure.file, figure);
      out.files.push_back(folder / figure.file);
    }
  return out;
}

}  // namespace farlab::experiment
