#include "headless/unknown_name.h"

#include <fmt/format.h>

#include <algorithm>
#include <numeric>
#include <string_view>
#include <vector>

namespace farlab::headless {

namespace {

// Edits from a to b: insertions, deletions, substitutions and swaps of two neighbours
// ("--sede" for "--seed"), each one edit (the optimal string alignment distance).
std::size_t edit_distance(std::string_view a, std::string_view b) {
  const std::size_t n = b.size() + 1;
  std::vector<std::size_t> before(n), last(n), row(n);  // rows i - 2, i - 1 and i
  std::iota(last.begin(), last.end(), std::size_t{0});
  for (std::size_t i = 1; i <= a.size(); ++i) {
    row[0] = i;
    for (std::size_t j = 1; j < n; ++j) {
      row[j] = std::min({last[j] + 1, row[j - 1] + 1, last[j - 1] + (a[i - 1] != b[j - 1])});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) row[j] = std::min(row[j], before[j - 2] + 1);
    }
    before.swap(last);
    last.swap(row);
  }
  return last[n - 1];
}

std::string_view without_dashes(std::string_view name) {
  return name.substr(std::min(name.find_first_not_of('-'), name.size()));
}

// The known name `word` most likely meant: one or two edits away, at most a third of its
// letters (so that "--x" suggests nothing), or the start of it (--out for --output); dashes
// are not counted, so that -scenario finds --scenario.
std::optional<std::string> nearest_name(std::string_view word, const std::vector<std::string>& names) {
  const std::string_view typed = without_dashes(word);
  std::optional<std::string> nearest;
  std::size_t nearest_distance = 0;
  for (const std::string& name : names) {
    const std::string_view known = without_dashes(name);
    const std::size_t d = edit_distance(typed, known);
    const std::size_t longer = std::max(typed.size(), known.size());
    const std::string_view shorter = typed.size() < known.size() ? typed : known;
    const bool starts_alike = shorter.size() >= 3 && (typed.starts_with(known) || known.starts_with(typed));
    if ((d <= 2 && 3 * d <= longer) || starts_alike)
      if (!nearest || d < nearest_distance) {
        nearest = name;
        nearest_distance = d;
      }
  }
  return nearest;
}

std::string unknown(std::string_view word, std::string_view problem, const std::optional<std::string>& near,
                    std::string_view command) {
  return near ? fmt::format("{}: {}; did you mean {}?", word, problem, *near)
              : fmt::format("{}: {} (see {} --help)", word, problem, command);
}

// The line for the first word `app` did not know, `app` being the program or a subcommand of it.
std::string unknown_word_message(const CLI::App& program, const CLI::App& app, const std::string& word) {
  const bool top = &app == &program;
  const std::string command = top ? program.get_name() : program.get_name() + " " + app.get_name();
  if (word.starts_with('-')) {
    const std::string typed = word.substr(0, word.find('='));  // --scenaro=x
    std::vector<std::string> flags;
    for (const CLI::Option* o : app.get_options()) {
      for (const std::string& n : o->get_lnames()) flags.push_back("--" + n);
      for (const std::string& n : o->get_snames()) flags.push_back("-" + n);
    }
    return unknown(typed, fmt::format("{} has no such flag", app.get_name()), nearest_name(typed, flags), command);
  }
  if (!top) return fmt::format("{}: unexpected argument (see {} --help)", word, command);
  std::vector<std::string> subcommands;
  for (const CLI::App* sub : program.get_subcommands({})) subcommands.push_back(sub->get_name());
  return unknown(word, "no such subcommand", nearest_name(word, subcommands), command);
}

}  // namespace

std::optional<std::string> unknown_name_message(const CLI::App& program) {
  // From the program down the subcommands chosen; the first word is named, as later ones may be
  // a mistyped flag's value.
  for (const CLI::App* app = &program; app;) {
    if (app->get_allow_extras() || app->get_prefix_command()) return std::nullopt;
    const std::vector<std::string> words = app->remaining();
    if (!words.empty()) return unknown_word_message(program, *app, words.front());
    const std::vector<CLI::App*> chosen = app->get_subcommands();
    app = chosen.empty() ? nullptr : chosen.front();
  }
  return std::nullopt;
}

}  // namespace farlab::headless
