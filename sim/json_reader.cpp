#include "sim/json_reader.h"

#include <fmt/format.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <set>
#include <system_error>

#include "sim/file_error.h"
#include "sim/printable.h"

namespace farlab {

using nlohmann::json;

namespace {

bool plain_name(std::string_view key) {
  return !key.empty() && std::all_of(key.begin(), key.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_';
  });
}

std::string entries(std::size_t n) { return fmt::format("{} {}", n, n == 1 ? "entry" : "entries"); }

// nlohmann's message without its "[json.exception...] parse error at " preamble, kept to one
// printable line: the excerpt after "last read:" can be a whole unterminated string.
std::string short_reason(const json::exception& e) {
  std::string_view w = e.what();
  if (const auto close = w.find("] "); w.starts_with("[json.exception.") && close != w.npos) w.remove_prefix(close + 2);
  for (std::string_view preamble : {"parse error at ", "parse error: "})
    if (w.starts_with(preamble)) w.remove_prefix(preamble.size());
  // Cut before escaping, on a character boundary, so that no escape or UTF-8 sequence is cut in two.
  constexpr std::size_t kMaxReason = 200;
  if (w.size() <= kMaxReason) return printable(w);
  std::size_t cut = kMaxReason - 3;
  while (cut > 0 && (static_cast<unsigned char>(w[cut]) & 0xC0) == 0x80) --cut;
  return printable(w.substr(0, cut)) + "...";
}

// Where the parser is, so that problems it finds without naming a place (a number too large
// for a double) and duplicate keys, which nlohmann resolves silently by keeping the last one,
// can name their field.
class ParsePosition {
 public:
  explicit ParsePosition(std::string_view source) : source_(source) {}

  bool on_event(json::parse_event_t event, const json& parsed) {
    switch (event) {
      case json::parse_event_t::object_start: frames_.emplace_back().array = false; break;
      case json::parse_event_t::array_start: frames_.emplace_back().array = true; break;
      case json::parse_event_t::key: {
        Frame& frame = frames_.back();
        frame.key = parsed.get<std::string>();
        frame.has_key = true;
        if (!frame.keys.insert(frame.key).second)
          throw FileError(std::string(source_), path(), "is given more than once");
        break;
      }
      case json::parse_event_t::object_end:
      case json::parse_event_t::array_end:
        frames_.pop_back();
        finish_entry();
        break;
      case json::parse_event_t::value: finish_entry(); break;
    }
    return true;
  }

  std::string path() const {
    std::string p;
    for (const Frame& f : frames_) {
      if (f.array)
        p = element_path(p, f.index);
      else if (f.has_key)
        p = member_path(p, f.key);
    }
    return p;
  }

 private:
  struct Frame {
    bool array = false;
    std::size_t index = 0;  // entries of an array finished so far: the one being read
    bool has_key = false;
    std::string key;  // the member of an object being read
    std::set<std::string, std::less<>> keys;
  };

  void finish_entry() {
    if (!frames_.empty() && frames_.back().array) ++frames_.back().index;
  }

  std::string_view source_;
  std::vector<Frame> frames_;
};

std::string number_out_of_range(const json::exception& e) {
  // nlohmann says "number overflow parsing '1e400'"; say it the way the other messages do.
  const std::string_view w = e.what();
  const auto open = w.find('\''), close = w.rfind('\'');
  if (open == w.npos || close <= open) return short_reason(e);
  return fmt::format("number {} is out of range", w.substr(open + 1, close - open - 1));
}

}  // namespace

std::string read_file_bytes(const std::filesystem::path& path) {
  const std::string source = path.string();
  const auto cannot = [&](std::string_view what, std::error_code ec) {
    return FileError(source, "", fmt::format("{}: {}", what, ec.message()));
  };
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (ec) throw cannot("cannot open", ec);
  // Reading a directory, a FIFO or a device whole could fail late or never end.
  if (std::filesystem::is_directory(status))
    throw cannot("cannot open", std::make_error_code(std::errc::is_a_directory));
  if (!std::filesystem::is_regular_file(status)) throw FileError(source, "", "cannot open: not a regular file");

  struct Close {
    void operator()(std::FILE* f) const { std::fclose(f); }
  };
  const std::unique_ptr<std::FILE, Close> file(std::fopen(path.c_str(), "rb"));
  if (!file) throw cannot("cannot open", std::error_code(errno, std::generic_category()));
  std::string bytes;
  char buffer[1 << 16];
  while (const std::size_t n = std::fread(buffer, 1, sizeof buffer, file.get())) {
    if (bytes.size() + n > kMaxFileBytes)
      throw FileError(source, "",
                      fmt::format("file is larger than the {} MiB a farlab file may hold", kMaxFileBytes >> 20));
    bytes.append(buffer, n);
  }
  if (std::ferror(file.get())) throw cannot("cannot read", std::error_code(errno, std::generic_category()));
  if (bytes.empty()) throw FileError(source, "", "file is empty");
  return bytes;
}

json parse_json_text(std::string_view text, std::string_view source) {
  ParsePosition position(source);
  try {
    return json::parse(text.data(), text.data() + text.size(),
                       [&](int, json::parse_event_t event, json& parsed) { return position.on_event(event, parsed); });
  } catch (const json::out_of_range& e) {
    // The parser's only out-of-range failure (406) is a number beyond a double's range.
    throw FileError(std::string(source), position.path(), number_out_of_range(e));
  } catch (const json::exception& e) {
    throw FileError(std::string(source), "", "not valid JSON: " + short_reason(e));
  }
}

std::string member_path(std::string_view parent, std::string_view key) {
  if (!plain_name(key)) return fmt::format("{}[{}]", parent, json_quoted(key));
  return parent.empty() ? std::string(key) : fmt::format("{}.{}", parent, key);
}

std::string element_path(std::string_view parent, std::size_t index) { return fmt::format("{}[{}]", parent, index); }

std::string json_quoted(std::string_view text) {
  return json(std::string(text)).dump(-1, ' ', false, json::error_handler_t::replace);
}

std::string describe_json(const json& value) {
  if (value.is_number_float() && !std::isfinite(value.get<double>())) return fmt::format("{}", value.get<double>());
  if (value.is_number()) return value.dump();
  return value.type_name();
}

void JsonField::fail(std::string problem) const { throw FileError(std::string(source_), path_, std::move(problem)); }

void JsonField::fail_at(std::string_view relative_path, std::string problem) const {
  std::string full = path_;
  if (!full.empty() && !relative_path.starts_with('[')) full += '.';
  full += relative_path;
  throw FileError(std::string(source_), std::move(full), std::move(problem));
}

void JsonField::require_object() const {
  if (!value_->is_object()) fail("must be an object, got " + describe_json(*value_));
}

std::string_view JsonField::require_format(std::initializer_list<std::string_view> formats) const {
  require_object();
  std::string expected;
  for (std::string_view f : formats) expected += (expected.empty() ? "" : " or ") + json_quoted(f);
  const auto it = value_->find("format");
  if (it == value_->end()) fail_at("format", fmt::format("is missing (expected {})", expected));
  if (it->is_string())
    for (std::string_view f : formats)
      if (it->get_ref<const std::string&>() == f) return f;
  fail_at("format", fmt::format("expected {}, got {}", expected,
                                it->is_string() ? json_quoted(it->get_ref<const std::string&>()) : describe_json(*it)));
}

void JsonField::reject_unknown_members(std::span<const std::string_view> known, std::string_view problem) const {
  require_object();
  for (const auto& [key, value] : value_->items())
    if (std::find(known.begin(), known.end(), key) == known.end())
      throw FileError(std::string(source_), member_path(path_, key), std::string(problem));
}

JsonField JsonField::member(std::string_view key) const {
  if (auto m = optional_member(key)) return *m;
  throw FileError(std::string(source_), member_path(path_, key), "is missing");
}

std::optional<JsonField> JsonField::optional_member(std::string_view key) const {
  require_object();
  const auto it = value_->find(key);
  if (it == value_->end()) return std::nullopt;
  return JsonField(*it, source_, member_path(path_, key));
}

std::size_t JsonField::array_size() const {
  if (!value_->is_array()) fail("must be an array, got " + describe_json(*value_));
  return value_->size();
}

JsonField JsonField::element(std::size_t index) const {
  if (index >= array_size()) fail(fmt::format("has {}, no entry {}", entries(value_->size()), index));
  return JsonField((*value_)[index], source_, element_path(path_, index));
}

namespace {

// `expected` names what was wanted ("an integer", "an integer or null") in the message.
int to_int(const JsonField& f, std::string_view expected) {
  const json& v = f.json();
  constexpr auto lo = std::numeric_limits<int>::min(), hi = std::numeric_limits<int>::max();
  const auto out_of_range = [&] {
    f.fail(fmt::format("must be an integer from {} to {}, got {}", lo, hi, describe_json(v)));
  };
  if (v.is_number_unsigned()) {
    if (v.get<std::uint64_t>() > static_cast<std::uint64_t>(hi)) out_of_range();
    return static_cast<int>(v.get<std::uint64_t>());
  }
  if (v.is_number_integer()) {
    const auto i = v.get<std::int64_t>();
    if (i < lo || i > hi) out_of_range();
    return static_cast<int>(i);
  }
  // Integers too long for 64 bits reach us as doubles: say they are out of range, not fractional.
  if (v.is_number_float() && std::isfinite(v.get<double>()) && std::trunc(v.get<double>()) == v.get<double>() &&
      std::fabs(v.get<double>()) > hi)
    out_of_range();
  f.fail(fmt::format("must be {}, got {}", expected, describe_json(v)));
}

double to_number(const JsonField& f, std::string_view expected) {
  const json& v = f.json();
  if (!v.is_number()) f.fail(fmt::format("must be {}, got {}", expected, describe_json(v)));
  const double d = v.get<double>();
  // Parsed text is always finite; a document built in code need not be.
  if (!std::isfinite(d)) f.fail(fmt::format("must be a finite number, got {}", describe_json(v)));
  return d;
}

}  // namespace

int JsonField::as_int() const { return to_int(*this, "an integer"); }

double JsonField::as_number() const { return to_number(*this, "a number"); }

bool JsonField::as_bool() const {
  if (!value_->is_boolean()) fail("must be true or false, got " + describe_json(*value_));
  return value_->get<bool>();
}

std::string JsonField::as_string() const {
  if (!value_->is_string()) fail("must be a string, got " + describe_json(*value_));
  return value_->get<std::string>();
}

std::optional<int> JsonField::as_optional_int() const {
  if (value_->is_null()) return std::nullopt;
  return to_int(*this, "an integer or null");
}

std::optional<double> JsonField::as_optional_number() const {
  if (value_->is_null()) return std::nullopt;
  return to_number(*this, "a number or null");
}

Cell JsonField::as_cell() const {
  if (!value_->is_array()) fail("must be a cell [x, y], got " + describe_json(*value_));
  if (value_->size() != 2) fail("must be a cell [x, y], got an array of " + entries(value_->size()));
  return Cell{element(0).as_int(), element(1).as_int()};
}

std::vector<Cell> JsonField::as_cells() const {
  const std::size_t n = array_size();
  std::vector<Cell> cells;
  cells.reserve(n);
  for (std::size_t i = 0; i < n; ++i) cells.push_back(element(i).as_cell());
  return cells;
}

}  // namespace farlab
