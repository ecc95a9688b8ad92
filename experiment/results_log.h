#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "experiment/result_record.h"

namespace farlab::experiment {

// What a results.jsonl holds, read tolerantly of the end a killed run may leave.
struct ResultsLog {
  std::vector<ResultRecord> records;  // one per job, in file order
  std::vector<std::size_t> line_of;   // the line number of each record
  std::vector<std::string> warnings;  // a damaged last line, repeated jobs
  // Bytes up to the end of the last good line; less than the file when its end is damaged.
  std::uintmax_t good_bytes = 0;
  bool damaged_end = false;
};

// Reads results text. A line counts when it is complete (ends in '\n') and a result; a last line
// that is not (a write cut short by a kill, a disk filling up) is left out with a warning, and
// good_bytes ends before it. Any other bad line throws FileError naming `source` and the line.
// A job found twice keeps its first line, with a warning.
ResultsLog parse_results_log(std::string_view text, std::string_view source);
// Reads a results.jsonl; a missing file holds no results.
ResultsLog read_results_log(const std::filesystem::path& path);

// The one writer of a results.jsonl. Each line goes out in a single write() of the whole line to
// a file opened for appending, then fsync(), so a line is in the file whole or not at all even
// when the process is killed mid-job, and none is lost to a crash of the machine once append
// returned.
class ResultsAppender {
 public:
  // Opens (creating) the file and takes an exclusive lock on it; throws std::runtime_error when
  // another experiment holds the lock, std::system_error when it cannot be opened.
  explicit ResultsAppender(const std::filesystem::path& path);
  ~ResultsAppender();
  ResultsAppender(const ResultsAppender&) = delete;
  ResultsAppender& operator=(const ResultsAppender&) = delete;

  // Cuts the file to `bytes` (a damaged end found by read_results_log); throws std::system_error.
  void truncate(std::uintmax_t bytes);
  // Appends a complete line (ending in '\n'); throws std::system_error.
  void append(std::string_view line);

 private:
  std::filesystem::path path_;
  int fd_ = -1;
};

}  // namespace farlab::experiment
