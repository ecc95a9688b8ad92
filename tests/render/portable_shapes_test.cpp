#include "render/portable_shapes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <compare>
#include <cstdlib>
#include <memory>
#include <ostream>
#include <vector>

#include "render/offscreen_renderer.h"
#include "render/png_file.h"
#include "tests/render/render_test_support.h"

namespace farlab {
namespace {

using namespace render;

constexpr ImU32 kRed = IM_COL32(200, 0, 0, 255);

struct Vertex {
  float x, y;
  unsigned alpha;
  friend bool operator==(const Vertex&, const Vertex&) = default;
  friend auto operator<=>(const Vertex&, const Vertex&) = default;
};

std::ostream& operator<<(std::ostream& out, const Vertex& v) {
  return out << "(" << v.x << ", " << v.y << " alpha " << v.alpha << ")";
}

// A draw list of its own ImGui context, anti-aliased as ImGui's frames make them.
class RenderShapes : public ::testing::Test {
 protected:
  RenderShapes() : previous_(ImGui::GetCurrentContext()), context_(ImGui::CreateContext()) {
    ImGui::SetCurrentContext(context_);
    ImGui::GetIO().Fonts->Build();
    list_ = std::make_unique<ImDrawList>(ImGui::GetDrawListSharedData());
    list_->_ResetForNewFrame();
    list_->Flags = ImDrawListFlags_AntiAliasedLines | ImDrawListFlags_AntiAliasedFill;
  }
  ~RenderShapes() override {
    list_.reset();
    ImGui::DestroyContext(context_);
    ImGui::SetCurrentContext(previous_);
  }

  // The vertices `draw` adds to the list; its indices must all name them.
  template <typename Draw>
  std::vector<Vertex> drawn(Draw draw) {
    const int first = list_->VtxBuffer.Size, first_index = list_->IdxBuffer.Size;
    draw(list_.get());
    std::vector<Vertex> out;
    for (int i = first; i < list_->VtxBuffer.Size; ++i) {
      const ImDrawVert& v = list_->VtxBuffer[i];
      out.push_back({v.pos.x, v.pos.y, v.col >> IM_COL32_A_SHIFT});
    }
    indices_ = list_->IdxBuffer.Size - first_index;
    for (int i = first_index; i < list_->IdxBuffer.Size; ++i) {
      EXPECT_GE(list_->IdxBuffer[i], first);
      EXPECT_LT(list_->IdxBuffer[i], list_->VtxBuffer.Size);
    }
    return out;
  }

  ImGuiContext* previous_;
  ImGuiContext* context_;
  std::unique_ptr<ImDrawList> list_;
  int indices_ = 0;
};

// Exact values: an axis-aligned stroke has normals of exactly 1, where rsqrtss's would put the
// edges at 9.500092 and 11.499908.
TEST_F(RenderShapes, AThickLineIsAnOpaqueCoreBetweenTwoClearFringes) {
  const std::vector<Vertex> v = drawn([](ImDrawList* dl) { add_line(dl, ImVec2(10, 10), ImVec2(20, 10), kRed, 3); });
  const std::vector<Vertex> expected = {{10.5f, 8.5f, 0}, {10.5f, 9.5f, 255}, {10.5f, 11.5f, 255}, {10.5f, 12.5f, 0},
                                        {20.5f, 8.5f, 0}, {20.5f, 9.5f, 255}, {20.5f, 11.5f, 255}, {20.5f, 12.5f, 0}};
  EXPECT_EQ(v, expected);
  EXPECT_EQ(indices_, 18);
}

TEST_F(RenderShapes, AThinLineIsAFullColourLineBetweenTwoFringes) {
  const std::vector<Vertex> expected = {{10.5f, 9.5f, 0}, {10.5f, 10.5f, 255}, {10.5f, 11.5f, 0},
                                        {20.5f, 9.5f, 0}, {20.5f, 10.5f, 255}, {20.5f, 11.5f, 0}};
  for (const float thickness : {1.0f, 0.5f})
    EXPECT_EQ(drawn([&](ImDrawList* dl) { add_line(dl, ImVec2(10, 10), ImVec2(20, 10), kRed, thickness); }), expected)
        << thickness;
  list_->_FringeScale = 0.5f;  // zoomed in twice: half the fringe
  const std::vector<Vertex> half = {{10.5f, 10.0f, 0}, {10.5f, 10.5f, 255}, {10.5f, 11.0f, 0},
                                    {20.5f, 10.0f, 0}, {20.5f, 10.5f, 255}, {20.5f, 11.0f, 0}};
  EXPECT_EQ(drawn([&](ImDrawList* dl) { add_line(dl, ImVec2(10, 10), ImVec2(20, 10), kRed, 0.5f); }), half);
}

TEST_F(RenderShapes, AnOutlineMitresItsCorners) {
  const std::vector<Vertex> v = drawn([](ImDrawList* dl) { add_rect(dl, ImVec2(10, 10), ImVec2(20, 20), kRed, 0, 1); });
  ASSERT_EQ(v.size(), 12u);
  // Through the border pixels' centres, each corner's fringe a diagonal pixel out and in.
  EXPECT_EQ(v[0], (Vertex{9.5f, 9.5f, 0}));
  EXPECT_EQ(v[1], (Vertex{10.5f, 10.5f, 255}));
  EXPECT_EQ(v[2], (Vertex{11.5f, 11.5f, 0}));
  EXPECT_EQ(v[7], (Vertex{19.5f, 19.5f, 255}));
  EXPECT_EQ(indices_, 4 * 12);
}

TEST_F(RenderShapes, AFillFadesOutwardsWhicheverItsWinding) {
  std::vector<ImVec2> square = {ImVec2(0, 0), ImVec2(10, 0), ImVec2(10, 10), ImVec2(0, 10)};  // clockwise on screen
  std::vector<Vertex> clockwise = drawn([&](ImDrawList* dl) { add_convex_filled(dl, square, kRed); });
  std::reverse(square.begin(), square.end());
  std::vector<Vertex> anticlockwise = drawn([&](ImDrawList* dl) { add_convex_filled(dl, square, kRed); });
  EXPECT_EQ(indices_, 2 * 3 + 4 * 6);
  std::sort(clockwise.begin(), clockwise.end());
  std::sort(anticlockwise.begin(), anticlockwise.end());
  EXPECT_EQ(clockwise, anticlockwise);
  // Half a fringe in, opaque; half a fringe out, clear.
  EXPECT_NE(std::find(clockwise.begin(), clockwise.end(), Vertex{0.5f, 0.5f, 255}), clockwise.end());
  EXPECT_NE(std::find(clockwise.begin(), clockwise.end(), Vertex{-0.5f, -0.5f, 0}), clockwise.end());
  EXPECT_NE(std::find(clockwise.begin(), clockwise.end(), Vertex{9.5f, 9.5f, 255}), clockwise.end());
  EXPECT_NE(std::find(clockwise.begin(), clockwise.end(), Vertex{10.5f, 10.5f, 0}), clockwise.end());
}

TEST_F(RenderShapes, WithoutAntiAliasingStrokesAreBareQuadsAndFillsBarePolygons) {
  list_->Flags = 0;
  std::vector<Vertex> line = drawn([](ImDrawList* dl) { add_line(dl, ImVec2(10, 10), ImVec2(20, 10), kRed, 2); });
  std::sort(line.begin(), line.end());
  const std::vector<Vertex> quad = {{10.5f, 9.5f, 255}, {10.5f, 11.5f, 255}, {20.5f, 9.5f, 255}, {20.5f, 11.5f, 255}};
  EXPECT_EQ(line, quad);
  const std::array<ImVec2, 3> corners = {ImVec2(0, 0), ImVec2(10, 0), ImVec2(10, 10)};
  const std::vector<Vertex> triangle = {{0, 0, 255}, {10, 0, 255}, {10, 10, 255}};
  EXPECT_EQ(drawn([&](ImDrawList* dl) { add_convex_filled(dl, corners, kRed); }), triangle);
  EXPECT_EQ(indices_, 3);
}

TEST_F(RenderShapes, ACircleRunsHalfAPixelInsideItsRadius) {
  const std::vector<Vertex> v = drawn([](ImDrawList* dl) { add_circle(dl, ImVec2(50, 50), 10, kRed, 4, 1); });
  ASSERT_EQ(v.size(), 12u);
  // The full-colour line of each point, from angle 0 clockwise on screen.
  EXPECT_EQ(v[1], (Vertex{59.5f, 50, 255}));
  EXPECT_EQ(v[4], (Vertex{50, 59.5f, 255}));
  EXPECT_EQ(v[7], (Vertex{40.5f, 50, 255}));
  EXPECT_EQ(v[10], (Vertex{50, 40.5f, 255}));
  EXPECT_TRUE(drawn([](ImDrawList* dl) { add_circle(dl, ImVec2(50, 50), 10, IM_COL32(200, 0, 0, 0), 4, 1); }).empty());
}

TEST_F(RenderShapes, RoundingUnderHalfAPixelLeavesImGuisRectangle) {
  const std::vector<Vertex> square =
      drawn([](ImDrawList* dl) { add_rounded_rect_filled(dl, ImVec2(0, 0), ImVec2(10, 10), kRed, 0.4f); });
  EXPECT_EQ(square.size(), 4u);
  EXPECT_EQ(indices_, 6);
  // Rounded: each corner an arc of a few points, all within half a fringe of the rectangle (a
  // little more where the arc's joins mitre it).
  const std::vector<Vertex> rounded =
      drawn([](ImDrawList* dl) { add_rounded_rect_filled(dl, ImVec2(0, 0), ImVec2(20, 10), kRed, 3); });
  EXPECT_GT(rounded.size(), 16u);
  for (const Vertex& p : rounded) {
    EXPECT_GE(p.x, -0.6f);
    EXPECT_LE(p.x, 20.6f);
    EXPECT_GE(p.y, -0.6f);
    EXPECT_LE(p.y, 10.6f);
  }
}

class RenderShapesLikeImGui : public testing::TempFolderTest {};

// farlab's shapes look as ImGui's did: the two draw the same shapes to within two levels. Not
// exactly: ImGui's vertices carry rsqrtss's error, its circles glibc's sinf, and its integer-width
// lines sample a baked texture where farlab's are geometry of the same profile. And a stroke's
// square ends have no fringe: a pixel whose centre lies within rsqrtss's error of one is in on
// one side and out on the other (here one pixel).
TEST_F(RenderShapesLikeImGui, TheSameShapesToWithinTwoLevels) {
  const auto picture = [&](bool imgui, const std::string& name) {
    OffscreenRenderer renderer(320, 240);
    const Image& image = renderer.render([&](ImDrawList* dl, ImVec2, const Fonts&) {
      const ImU32 ink = IM_COL32(30, 60, 160, 255), fill = IM_COL32(220, 60, 30, 230);
      for (int i = 0; i < 6; ++i) {
        const float t = 1.0f + 0.7f * i, y = 12.0f + 18 * i;
        const ImVec2 a(10, y), b(150, y + 4.0f * i);
        imgui ? dl->AddLine(a, b, ink, t) : add_line(dl, a, b, ink, t);
      }
      imgui ? dl->AddRect(ImVec2(170, 10), ImVec2(230, 60), ink, 0, 0, 2)
            : add_rect(dl, ImVec2(170, 10), ImVec2(230, 60), ink, 0, 2);
      imgui ? dl->AddRect(ImVec2(240, 10), ImVec2(310, 60), ink, 8, 0, 1.5f)
            : add_rect(dl, ImVec2(240, 10), ImVec2(310, 60), ink, 8, 1.5f);
      imgui ? dl->AddCircleFilled(ImVec2(200, 110), 28, fill, 48)
            : add_circle_filled(dl, ImVec2(200, 110), 28, fill, 48);
      imgui ? dl->AddCircle(ImVec2(200, 110), 28, ink, 48, 2.5f) : add_circle(dl, ImVec2(200, 110), 28, ink, 48, 2.5f);
      imgui ? dl->AddRectFilled(ImVec2(250, 80), ImVec2(310, 140), fill, 6)
            : add_rounded_rect_filled(dl, ImVec2(250, 80), ImVec2(310, 140), fill, 6);
      const std::array<ImVec2, 5> zigzag = {ImVec2(20, 160), ImVec2(60, 220), ImVec2(100, 170), ImVec2(140, 225),
                                            ImVec2(180, 180)};
      imgui ? dl->AddPolyline(zigzag.data(), 5, ink, 0, 3) : add_polyline(dl, zigzag, ink, false, 3);
      const std::array<ImVec2, 3> arrow = {ImVec2(300, 200), ImVec2(250, 230), ImVec2(250, 170)};
      imgui ? dl->AddConvexPolyFilled(arrow.data(), 3, fill) : add_convex_filled(dl, arrow, fill);
    });
    write_png_file(path(name), image);
    return image;
  };
  const Image theirs = picture(true, "imgui.png"), ours = picture(false, "farlab.png");
  int apart = 0, differing = 0;  // pixels more than two levels apart, and apart at all
  for (std::size_t i = 0; i < ours.rgba.size(); i += 4) {
    int d = 0;
    for (std::size_t c = i; c < i + 4; ++c)
      d = std::max(d, std::abs(static_cast<int>(ours.rgba[c]) - static_cast<int>(theirs.rgba[c])));
    apart += d > 2;
    differing += d > 0;
  }
  EXPECT_LE(apart, 3) << dir_;
  EXPECT_GT(differing, 0) << "both pictures came from one tessellation";
}

}  // namespace
}  // namespace farlab
