#pragma once

#include <stdexcept>
#include <string>
#include <utility>

#include "sim/printable.h"

namespace farlab {

// Why a farlab file (or a JSON document standing for one) cannot be read. what() is one
// line, "FILE: FIELD: PROBLEM", e.g. "bad.json: fires[2]: cell (9, 1) is outside the 8x8
// field"; FIELD is left out for problems of the whole file ("bad.json: file is empty"). Control
// characters and bytes that are not UTF-8 are escaped in what() (sim/printable.h), not in the parts.
struct FileError : std::runtime_error {
  FileError(std::string file, std::string field, std::string problem)
      : std::runtime_error(one_line(file, field, problem)),
        file(std::move(file)),
        field(std::move(field)),
        problem(std::move(problem)) {}

  std::string file;     // the path or source name, as the caller gave it
  std::string field;    // "width", "fires[2]", "params.CE"; empty for the whole file
  std::string problem;  // what is wrong, e.g. "must be an integer, got string"

 private:
  static std::string one_line(const std::string& file, const std::string& field, const std::string& problem) {
    std::string line;
    for (const std::string* part : {&file, &field, &problem}) {
      if (part->empty()) continue;
      if (!line.empty()) line += ": ";
      line += *part;
    }
    // A path, key or value holding a line break must not split the message a log or status bar
    // shows, nor a byte that is not UTF-8 break the terminal or the window's text.
    return printable(line);
  }
};

}  // namespace farlab
