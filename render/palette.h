#pragma once

#include <imgui.h>

#include <array>
#include <cstdint>

#include "sim/risk.h"
#include "sim/scenario.h"

namespace farlab::render {

// Colours as 0xRRGGBB, the form tests compare PNG pixels against.
using Rgb = std::uint32_t;

// The ImGui colour of an 0xRRGGBB value with an alpha.
constexpr ImU32 im(Rgb rgb, std::uint8_t alpha = 255) {
  return IM_COL32((rgb >> 16) & 0xFF, (rgb >> 8) & 0xFF, rgb & 0xFF, alpha);
}

// Mixes two colours: t = 0 gives a, t = 1 gives b.
Rgb mix(Rgb a, Rgb b, float t);

// The scene's colours. Hue is kept for meaning: red, blue and green for the risk classes (the
// paper's Figure 6), orange and yellow for fire; the path, the grid and obstacles stay free of
// those hues so that no mark can be taken for a PoI.
namespace palette {
inline constexpr Rgb kPaper = 0xFFFFFF;       // background and free cells
inline constexpr Rgb kGrid = 0xC8C8C8;        // cell borders
inline constexpr Rgb kFrame = 0x505050;       // field border, axes
inline constexpr Rgb kInk = 0x1A1A1A;         // text
inline constexpr Rgb kMutedInk = 0x5A5A5A;    // secondary text
inline constexpr Rgb kFire = 0xF26B1D;        // fire cell
inline constexpr Rgb kFlame = 0xFFB020;       // flame, outer
inline constexpr Rgb kFlameCore = 0xFFEB7A;   // flame, inner: the colour at a fire cell's centre
inline constexpr Rgb kObstacle = 0x3C3C3C;    // tree, hill, building
inline constexpr Rgb kNoFly = 0xE4E4E4;       // outside the area: a pale grey ...
inline constexpr Rgb kNoFlyHatch = 0xB8B8B8;  // ... hatched, like a map's restricted zone
inline constexpr Rgb kBase = 0xC9D3DD;        // base station pad
inline constexpr Rgb kBaseMark = 0x1A1A1A;    // the pad's ring and H
inline constexpr Rgb kHighRisk = 0xD7191C;
inline constexpr Rgb kModerateRisk = 0x1F4FD8;
inline constexpr Rgb kLowRisk = 0x18A040;
inline constexpr Rgb kRescuedRing = 0x111111;  // ring around a visited PoI
inline constexpr Rgb kPathStart = 0xAE93E8;    // path colour ramp: light at the start ...
inline constexpr Rgb kPathEnd = 0x2E0866;      // ... dark at the end
inline constexpr Rgb kCollision = 0x111111;
inline constexpr Rgb kUav = 0x202020;
inline constexpr Rgb kUavRotor = 0x8A9BA8;
inline constexpr Rgb kArrow = 0x2B2B2B;      // greedy-action overlay
inline constexpr Rgb kValueLow = 0xFFFFFF;   // value heat ramp ...
inline constexpr Rgb kValueHigh = 0x2AA5A0;  // ... to teal
inline constexpr Rgb kBatteryFull = 0x2E9E4F;
inline constexpr Rgb kBatteryLow = 0xD7191C;
inline constexpr Rgb kLostPoi = 0x3B2F2A;      // a PoI lost to the fire: charred
inline constexpr Rgb kArrivalSoon = 0xF08A5D;  // arrival-time heat: cells the fire reaches first ...
inline constexpr Rgb kArrivalLate = 0xFFF6E0;  // ... to those it reaches last (paler than fire)
inline constexpr Rgb kChartGrid = 0xE3E3E3;
inline constexpr Rgb kLegendBox = 0xA0A0A0;
inline constexpr Rgb kForecastFire = 0xA50F15;  // a forecast's chance of fire: clear at 0, this deep red at 1
}  // namespace palette

// The colour of a PoI of that risk class.
constexpr Rgb risk_color(Risk risk) {
  switch (risk) {
    case Risk::High: return palette::kHighRisk;
    case Risk::Moderate: return palette::kModerateRisk;
    case Risk::Low: return palette::kLowRisk;
  }
  return palette::kInk;
}

// A UAV's colours in a fleet (SPEC section 10): its path's ramp, light at the start to dark at
// the end, and its marker's body. UAV 0 keeps the lone UAV's, so a fleet of one looks as the lone
// UAV does. The hues are Paul Tol's "muted" scheme, made for colour-blind readers, without its
// green (the LR PoIs') and with its indigo as the lone UAV's violet; the markers also carry the
// UAV's number, so that no UAV is known by its colour alone.
struct UavColors {
  Rgb path_start, path_end, body;
};
inline constexpr std::array<UavColors, kMaxFleet> kUavColors = {{
    {palette::kPathStart, palette::kPathEnd, palette::kUav},  // violet
    {0x9FD4CA, 0x1D5E54, 0x1D5E54},                           // teal
    {0xDE9DBA, 0x6E1340, 0x6E1340},                           // wine
    {0xD9D98C, 0x5A5A0E, 0x5A5A0E},                           // olive
    {0xB4DEF2, 0x23739B, 0x23739B},                           // cyan
    {0xEDB1B9, 0x923443, 0x923443},                           // rose
    {0xEBDD9F, 0x7F6D1C, 0x7F6D1C},                           // sand
    {0xC2CAD3, 0x3A4756, 0x3A4756},                           // slate
}};

// UAV u's path colour at a fraction (0: first step, 1: last) of the episode.
inline Rgb path_color(float fraction, int uav = 0) {
  return mix(kUavColors[uav].path_start, kUavColors[uav].path_end, fraction);
}

}  // namespace farlab::render
