#pragma once

#include <imgui.h>

#include <chrono>
#include <functional>

namespace farlab::app {

// The draw commands of an expensive drawing (the training curves of 500000 episodes), kept and
// replayed into the frame's draw list, so the window redraws the figure only when it has changed
// and, while it keeps changing (live training), at most a few times a second.
class CachedDrawing {
 public:
  // Draws into `dl`: by calling `draw` (into a list of its own) when the drawing was marked
  // stale and its refresh interval has passed, or the rectangle moved; else by replaying.
  void draw(ImDrawList* dl, ImVec2 min, ImVec2 max, const std::function<void(ImDrawList*)>& draw);
  // The content changed: redraw at the next chance.
  void mark_stale() { stale_ = true; }

 private:
  void record(ImDrawListFlags flags, ImVec2 min, ImVec2 max, const std::function<void(ImDrawList*)>& draw);
  void replay(ImDrawList* dl) const;

  ImVector<ImDrawVert> vertices_;
  ImVector<ImDrawIdx> indices_;
  ImVector<ImDrawCmd> commands_;
  ImVec2 min_{-1, -1}, max_{-1, -1};
  bool stale_ = true;
  std::chrono::steady_clock::time_point recorded_{};
};

}  // namespace farlab::app
