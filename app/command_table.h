#pragma once

#include <functional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace farlab::app {

// A key as the window's input backend numbers it (GLFW's key codes), with the name shown for it.
struct Key {
  int code = 0;
  std::string_view name;
};

// A key with the modifiers held exactly; `repeat`: held down, it acts again at the key-repeat rate.
struct Shortcut {
  Key key;
  bool ctrl = false;
  bool shift = false;
  bool repeat = false;
};

// "Ctrl+Shift+S".
std::string to_string(const Shortcut& shortcut);

// One thing the user can do, however it is reached: a menu item, a key, a button.
struct Command {
  std::string id;
  std::string label;   // the menu item's text: "Step back"
  std::string button;  // a button's shorter text ("<"); empty: the label
  std::vector<Shortcut> shortcuts;
  std::function<void()> run;
  std::function<bool()> enabled = [] { return true; };
  std::function<bool()> checked;  // a toggle or a choice: whether it is on; empty: neither

  // "Ctrl+Y, Ctrl+Shift+Z"; empty without shortcuts.
  std::string keys() const;

  // Set while the table is filled: table.add(...).on({...}).when([&] { ... }).
  Command& on(std::vector<Shortcut> keys);
  Command& when(std::function<bool()> condition);
  Command& checked_when(std::function<bool()> condition);
  Command& with_button(std::string text);
};

// The lab's commands, read by the menu, the keyboard and the buttons alike, so that each does
// the same thing under the same conditions everywhere and the shortcut list cannot go stale.
class CommandTable {
 public:
  // Adds a command, always enabled and without shortcuts until the returned one is given them
  // (valid until the next add). Throws std::invalid_argument for an id already taken or no `run`.
  Command& add(std::string id, std::string label, std::function<void()> run);
  // The command of an id. Throws std::out_of_range naming an unknown id (a typo in the window's code).
  const Command& get(std::string_view id) const;
  // Runs the command if it is enabled; returns whether it ran.
  bool run(std::string_view id) const;
  // Runs the first enabled command with a shortcut `pressed` says was pressed with exactly the
  // modifiers held; returns whether one ran.
  bool dispatch(const std::function<bool(const Shortcut&)>& pressed, bool ctrl, bool shift) const;
  std::span<const Command> all() const { return commands_; }

 private:
  std::vector<Command> commands_;
};

}  // namespace farlab::app
