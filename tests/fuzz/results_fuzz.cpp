// The two readers of results.jsonl: the experiment's (FileError, or records whose lines write back
// and read again the same) and the plot command's summary (FileError or rows of runs).
#include "experiment/result_record.h"
#include "experiment/results_log.h"
#include "render/results_file.h"
#include "sim/file_error.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace farlab;
  const std::string_view text = fuzz::as_text(data, size);
  try {
    const experiment::ResultsLog log = experiment::parse_results_log(text, "results.jsonl");
    fuzz::require(log.records.size() == log.line_of.size(), "one line number per record");
    fuzz::require(log.good_bytes <= text.size(), "the good part lies inside the file");
    fuzz::require(log.damaged_end == (log.good_bytes < text.size()), "a damaged end is what lies past the good part");
    std::string written;
    for (const auto& record : log.records) written += experiment::result_line(record);
    const experiment::ResultsLog again = experiment::parse_results_log(written, "written");
    fuzz::require(again.records.size() == log.records.size() && !again.damaged_end, "the lines write back whole");
    fuzz::require(
        written ==
            [&] {
              std::string twice;
              for (const auto& record : again.records) twice += experiment::result_line(record);
              return twice;
            }(),
        "a line written reads back the same");
  } catch (const FileError&) {
  }
  try {
    for (const render::ResultRow& row : render::summarise_results(text, "results.jsonl").rows)
      fuzz::require(row.runs > 0, "a row summarises at least one run");
  } catch (const FileError&) {
  }
  return 0;
}
