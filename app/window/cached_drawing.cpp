#include "app/window/cached_drawing.h"

#include <algorithm>
#include <cstring>

namespace farlab::app {

namespace {

// How stale a changing drawing may get: curves growing at 300000 episodes a second are
// still read as growing at this rate.
constexpr auto kRefresh = std::chrono::milliseconds(500);

}  // namespace

void CachedDrawing::draw(ImDrawList* dl, ImVec2 min, ImVec2 max, const std::function<void(ImDrawList*)>& draw) {
  const auto now = std::chrono::steady_clock::now();
  const bool moved = min.x != min_.x || min.y != min_.y || max.x != max_.x || max.y != max_.y;
  if (moved || (stale_ && now - recorded_ >= kRefresh)) {
    record(dl->Flags, min, max, draw);
    recorded_ = now;
    stale_ = false;
  }
  replay(dl);
}

void CachedDrawing::record(ImDrawListFlags flags, ImVec2 min, ImVec2 max,
                           const std::function<void(ImDrawList*)>& draw) {
  ImDrawList list(ImGui::GetDrawListSharedData());
  list._ResetForNewFrame();
  // Anti-aliasing and 32-bit vertex offsets as the window's own lists have them.
  list.Flags = flags;
  list.PushTextureID(ImGui::GetIO().Fonts->TexID);
  list.PushClipRect(min, max);
  draw(&list);
  list.PopClipRect();
  list.PopTextureID();
  vertices_.swap(list.VtxBuffer);
  indices_.swap(list.IdxBuffer);
  commands_.swap(list.CmdBuffer);
  min_ = min;
  max_ = max;
}

void CachedDrawing::replay(ImDrawList* dl) const {
  for (const ImDrawCmd& cmd : commands_) {
    if (cmd.ElemCount == 0 || cmd.UserCallback != nullptr) continue;
    const ImDrawIdx* first = indices_.Data + cmd.IdxOffset;
    const auto [lo, hi] = std::minmax_element(first, first + cmd.ElemCount);
    const int vertex_count = static_cast<int>(*hi) - static_cast<int>(*lo) + 1;
    dl->PushClipRect(ImVec2(cmd.ClipRect.x, cmd.ClipRect.y), ImVec2(cmd.ClipRect.z, cmd.ClipRect.w), true);
    dl->PushTextureID(cmd.TextureId);
    dl->PrimReserve(static_cast<int>(cmd.ElemCount), vertex_count);
    std::memcpy(dl->_VtxWritePtr, vertices_.Data + cmd.VtxOffset + *lo, sizeof(ImDrawVert) * vertex_count);
    const ImDrawIdx base = static_cast<ImDrawIdx>(dl->_VtxCurrentIdx);
    for (unsigned i = 0; i < cmd.ElemCount; ++i) dl->_IdxWritePtr[i] = static_cast<ImDrawIdx>(base + (first[i] - *lo));
    dl->_VtxWritePtr += vertex_count;
    dl->_IdxWritePtr += cmd.ElemCount;
    dl->_VtxCurrentIdx += vertex_count;
    dl->PopTextureID();
    dl->PopClipRect();
  }
}

}  // namespace farlab::app
