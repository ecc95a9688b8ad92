#pragma once

#include <cstdint>
#include <filesystem>
#include <initializer_list>
#include <nlohmann/json.hpp>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "sim/cell.h"

namespace farlab {

// Readers refuse larger files rather than try to hold them whole (no farlab file comes near).
inline constexpr std::uintmax_t kMaxFileBytes = std::uintmax_t{256} << 20;

// The whole of a regular file, read in binary; FileError if it cannot be read, is empty or too large.
std::string read_file_bytes(const std::filesystem::path& path);

// Parses JSON text; FileError names `source` and, for duplicate keys and out-of-range numbers, the field.
nlohmann::json parse_json_text(std::string_view text, std::string_view source);

// The path of a member: ("params", "CE") -> "params.CE"; keys other than plain names are quoted.
std::string member_path(std::string_view parent, std::string_view key);
// The path of an array entry: ("fires", 2) -> "fires[2]".
std::string element_path(std::string_view parent, std::size_t index);

// A string as JSON writes it, quotes and escapes included: "X".
std::string json_quoted(std::string_view text);
// How a value is described after "got" in messages: numbers as written, others by their type.
std::string describe_json(const nlohmann::json& value);

// A value inside a parsed document and its path, for reading typed fields; every failure
// throws FileError naming the source, the path and the problem.
class JsonField {
 public:
  // `value` and `source` must outlive this field and every field taken from it.
  JsonField(const nlohmann::json& value, std::string_view source, std::string path = {})
      : value_(&value), source_(source), path_(std::move(path)) {}

  const nlohmann::json& json() const { return *value_; }
  const std::string& path() const { return path_; }
  std::string_view source() const { return source_; }

  // Throws FileError for this field.
  [[noreturn]] void fail(std::string problem) const;
  // Throws FileError for a field below this one, given by its relative path ("fires[2]").
  [[noreturn]] void fail_at(std::string_view relative_path, std::string problem) const;

  // Requires an object whose "format" member is exactly `format`.
  void require_format(std::string_view format) const { require_format({format}); }
  // Requires an object whose "format" member is one of `formats`; returns the one it is.
  std::string_view require_format(std::initializer_list<std::string_view> formats) const;
  // Requires an object; fails on the first member not in `known`, saying `problem`.
  void reject_unknown_members(std::initializer_list<std::string_view> known, std::string_view problem) const {
    reject_unknown_members(std::span<const std::string_view>(known.begin(), known.size()), problem);
  }
  void reject_unknown_members(std::span<const std::string_view> known, std::string_view problem) const;

  // A member that must be present ("is missing" otherwise); requires an object.
  JsonField member(std::string_view key) const;
  // A member that may be absent; requires an object.
  std::optional<JsonField> optional_member(std::string_view key) const;
  // The number of entries; requires an array.
  std::size_t array_size() const;
  // Entry `index` of an array; requires an array with more entries than that.
  JsonField element(std::size_t index) const;

  int as_int() const;        // an integer that fits in int; 3.0 and 3.5 are refused alike
  double as_number() const;  // any finite number
  bool as_bool() const;
  std::string as_string() const;
  std::optional<int> as_optional_int() const;        // an integer or null
  std::optional<double> as_optional_number() const;  // a number or null
  Cell as_cell() const;                              // [x, y], two integers
  std::vector<Cell> as_cells() const;                // an array of cells

 private:
  void require_object() const;

  const nlohmann::json* value_;
  std::string_view source_;
  std::string path_;
};

}  // namespace farlab
