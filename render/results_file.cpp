#include "render/results_file.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <tuple>

#include "sim/file_error.h"
#include "sim/json_reader.h"
#include "sim/presets.h"

namespace farlab::render {

namespace {

using nlohmann::json;

// Where a configuration sorts: by group (presets by size), then the hardest first, as Table IV.
struct ConfigurationKey {
  int group_size = 0;
  std::string group;
  int pois = -1, fires = -1, obstacles = -1;
  std::string label;
  bool operator<(const ConfigurationKey& o) const {
    // More PoIs, fires and obstacles first; the rest ascending.
    return std::tie(group_size, group, o.pois, o.fires, o.obstacles, label) <
           std::tie(o.group_size, o.group, pois, fires, obstacles, o.label);
  }
};

struct Job {
  ConfigurationKey configuration;
  std::string planner;
  std::string planner_preset;
  double coverage, safety, energy;
};

std::optional<std::string> string_member(const json& object, std::initializer_list<const char*> keys) {
  if (!object.is_object()) return std::nullopt;
  for (const char* key : keys)
    if (const auto it = object.find(key); it != object.end() && it->is_string()) return it->get<std::string>();
  return std::nullopt;
}

int int_member(const json& object, const char* key) {
  if (!object.is_object()) return -1;
  const auto it = object.find(key);
  return it != object.end() && it->is_number_integer() ? it->get<int>() : -1;
}

double metric(const json& line, const char* key, const std::string& file, const std::string& where) {
  const auto it = line.find(key);
  if (it == line.end()) throw FileError(file, where + ": " + key, "is missing");
  if (!it->is_number()) throw FileError(file, where + ": " + key, "must be a number, got " + describe_json(*it));
  const double v = it->get<double>();
  if (!std::isfinite(v)) throw FileError(file, where + ": " + key, "must be finite");
  return v;
}

// A scenario preset's name ("forest8"), or nothing.
std::optional<std::string> preset_name(const std::optional<std::string>& name) {
  if (name && find_preset(*name)) return name;
  return std::nullopt;
}

ConfigurationKey configuration_of(const json& line) {
  ConfigurationKey k;
  const auto member = line.find("configuration");
  const json& c = member != line.end() && member->is_object() ? *member : line;
  std::optional<std::string> group = string_member(c, {"field", "environment", "scenario_preset"});
  if (!group) group = preset_name(string_member(line, {"preset"}));
  if (!group && &c != &line) group = string_member(c, {"preset", "name"});
  k.pois = int_member(c, "pois");
  k.fires = int_member(c, "fires");
  k.obstacles = int_member(c, "obstacles");
  if (k.pois >= 0) {
    k.label = fmt::format("{} PoIs", k.pois);
    if (k.fires >= 0 || k.obstacles >= 0) {
      std::string second;
      if (k.fires >= 0) second = fmt::format("{} fires", k.fires);
      if (k.obstacles >= 0) second += fmt::format("{}{} obst.", second.empty() ? "" : ", ", k.obstacles);
      k.label += "\n" + second;
    }
  } else if (member != line.end() && member->is_string()) {
    k.label = member->get<std::string>();
  } else if (const auto file = string_member(line, {"scenario_file"})) {
    k.label = *file;  // experiment --scenarios DIR: one configuration per file
    if (!group) group = "scenarios";
  } else if (const auto scenario = string_member(line, {"scenario"})) {
    k.label = *scenario;
  } else {
    k.label = "all";
  }
  k.group = group.value_or("results");
  if (const Preset* p = find_preset(k.group)) k.group_size = p->side;
  return k;
}

int planner_rank(const std::string& planner) {
  // The paper's order: the proposal, then the benchmarks, then the reference ceiling.
  constexpr const char* order[] = {"qlearning", "ddqn", "a2c", "ga", "oracle"};
  for (int i = 0; i < 5; ++i)
    if (planner == order[i]) return i;
  return 5;
}

}  // namespace

ResultsSummary summarise_results(std::string_view text, std::string_view source) {
  const std::string file(source);
  ResultsSummary out;
  std::vector<Job> jobs;
  std::size_t line_number = 0;
  for (std::size_t start = 0; start < text.size();) {
    const std::size_t end = std::min(text.find('\n', start), text.size());
    const std::string_view raw = text.substr(start, end - start);
    const bool last = end + 1 >= text.size();
    start = end + 1;
    ++line_number;
    if (raw.find_first_not_of(" \t\r") == std::string_view::npos) continue;
    const std::string where = fmt::format("line {}", line_number);
    json line = json::parse(raw, nullptr, false);
    if (line.is_discarded() || !line.is_object()) {
      if (last) {
        out.warnings.push_back(
            fmt::format("{}: {}: not a complete JSON object (a cut-short write?): skipped", file, where));
        continue;
      }
      throw FileError(file, where, "not a JSON object");
    }
    Job job;
    const auto planner = string_member(line, {"planner"});
    if (!planner)
      throw FileError(file, where + ": planner", line.contains("planner") ? "must be a string" : "is missing");
    job.planner = *planner;
    job.configuration = configuration_of(line);
    const auto top_preset = string_member(line, {"preset"});
    job.planner_preset =
        string_member(line, {"planner_preset"}).value_or(preset_name(top_preset) ? "" : top_preset.value_or(""));
    job.coverage = metric(line, "coverage", file, where);
    job.safety = metric(line, "safety", file, where);
    job.energy = metric(line, "energy", file, where);
    jobs.push_back(std::move(job));
  }
  if (jobs.empty()) throw FileError(file, "", "no results");

  std::map<std::string, std::set<std::string>> presets_of;
  for (const Job& j : jobs) presets_of[j.planner].insert(j.planner_preset);
  struct Series {
    std::vector<double> coverage, safety, energy;
  };
  using Key = std::tuple<ConfigurationKey, int, std::string>;
  const auto less = [](const Key& a, const Key& b) {
    if (std::get<0>(a) < std::get<0>(b)) return true;
    if (std::get<0>(b) < std::get<0>(a)) return false;
    return std::tie(std::get<1>(a), std::get<2>(a)) < std::tie(std::get<1>(b), std::get<2>(b));
  };
  std::map<Key, Series, decltype(less)> groups(less);
  for (const Job& j : jobs) {
    std::string name = j.planner;
    if (presets_of[j.planner].size() > 1 && !j.planner_preset.empty()) name += " (" + j.planner_preset + ")";
    Series& s = groups[{j.configuration, planner_rank(j.planner), name}];
    s.coverage.push_back(j.coverage);
    s.safety.push_back(j.safety);
    s.energy.push_back(j.energy);
  }
  for (const auto& [key, s] : groups) {
    const ConfigurationKey& c = std::get<0>(key);
    out.rows.push_back({c.group, c.label, std::get<2>(key), mean_std(s.coverage), mean_std(s.safety),
                        mean_std(s.energy), static_cast<int>(s.coverage.size())});
  }
  return out;
}

ResultsSummary read_results_file(const std::filesystem::path& path) {
  return summarise_results(read_file_bytes(path), path.string());
}

}  // namespace farlab::render
