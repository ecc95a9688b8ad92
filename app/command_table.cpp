#include "app/command_table.h"

#include <stdexcept>

namespace farlab::app {

std::string to_string(const Shortcut& shortcut) {
  std::string text;
  if (shortcut.ctrl) text += "Ctrl+";
  if (shortcut.shift) text += "Shift+";
  text += shortcut.key.name;
  return text;
}

std::string Command::keys() const {
  std::string text;
  for (const Shortcut& s : shortcuts) {
    if (!text.empty()) text += ", ";
    text += to_string(s);
  }
  return text;
}

Command& Command::on(std::vector<Shortcut> keys) {
  shortcuts = std::move(keys);
  return *this;
}

Command& Command::when(std::function<bool()> condition) {
  enabled = std::move(condition);
  return *this;
}

Command& Command::checked_when(std::function<bool()> condition) {
  checked = std::move(condition);
  return *this;
}

Command& Command::with_button(std::string text) {
  button = std::move(text);
  return *this;
}

Command& CommandTable::add(std::string id, std::string label, std::function<void()> run) {
  if (!run) throw std::invalid_argument("command " + id + " does nothing");
  for (const Command& c : commands_) {
    if (c.id == id) throw std::invalid_argument("command " + id + " added twice");
  }
  Command& c = commands_.emplace_back();
  c.id = std::move(id);
  c.label = std::move(label);
  c.run = std::move(run);
  return c;
}

const Command& CommandTable::get(std::string_view id) const {
  for (const Command& c : commands_) {
    if (c.id == id) return c;
  }
  throw std::out_of_range("no command " + std::string(id));
}

bool CommandTable::run(std::string_view id) const {
  const Command& c = get(id);
  if (!c.enabled()) return false;
  c.run();
  return true;
}

bool CommandTable::dispatch(const std::function<bool(const Shortcut&)>& pressed, bool ctrl, bool shift) const {
  for (const Command& c : commands_) {
    for (const Shortcut& s : c.shortcuts) {
      if (s.ctrl == ctrl && s.shift == shift && pressed(s) && c.enabled()) {
        c.run();
        return true;
      }
    }
  }
  return false;
}

}  // namespace farlab::app
