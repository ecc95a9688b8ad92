#include "sim/json_writer.h"

#include <algorithm>

namespace farlab {

using nlohmann::ordered_json;

namespace {

// nlohmann writes the shortest text that reads back to the same double, and "4.0" for an
// integral double so its type survives too. Strings not valid UTF-8 (only possible from
// code, never from a file) get U+FFFD instead of an exception halfway through a save.
std::string scalar_text(const ordered_json& value) {
  return value.dump(-1, ' ', false, ordered_json::error_handler_t::replace);
}

void append(std::string& out, const ordered_json& value, int indent) {
  const bool flat_array = value.is_array() && std::none_of(value.begin(), value.end(),
                                                           [](const ordered_json& e) { return e.is_structured(); });
  if (!value.is_structured() || value.empty()) {
    out += scalar_text(value);
  } else if (flat_array) {
    out += '[';
    for (std::size_t i = 0; i < value.size(); ++i) {
      if (i > 0) out += ", ";
      out += scalar_text(value[i]);
    }
    out += ']';
  } else {
    // Multi-line objects and arrays of arrays: a diff then shows the one member or cell that changed.
    const bool object = value.is_object();
    out += object ? "{\n" : "[\n";
    bool first = true;
    for (auto it = value.begin(); it != value.end(); ++it) {
      if (!first) out += ",\n";
      first = false;
      out.append(indent + 2, ' ');
      if (object) {
        out += scalar_text(ordered_json(it.key()));
        out += ": ";
      }
      append(out, it.value(), indent + 2);
    }
    out += '\n';
    out.append(indent, ' ');
    out += object ? '}' : ']';
  }
}

}  // namespace

std::string to_file_text(const ordered_json& document) {
  std::string out;
  append(out, document, 0);
  out += '\n';
  return out;
}

ordered_json cell_to_json(Cell cell) { return ordered_json::array({cell.x, cell.y}); }

ordered_json cells_to_json(std::span<const Cell> cells) {
  ordered_json list = ordered_json::array();
  for (Cell c : cells) list.push_back(cell_to_json(c));
  return list;
}

}  // namespace farlab
