#include "sim/fire_spread.h"

#include <algorithm>

#include "sim/fire_random.h"
#include "sim/fire_timeline.h"

namespace farlab {

namespace {

// The bits of FireFront::neighbours: bit b stands for the neighbour n at offset c - n =
// (kDx[b], kDy[b]), in row-major order of that offset, the order the product is taken in.
constexpr std::array<int, 8> kDx = {-1, 0, 1, -1, 1, -1, 0, 1};
constexpr std::array<int, 8> kDy = {-1, -1, -1, 0, 0, 1, 1, 1};

}  // namespace

FireSpread::FireSpread(int width, int height, std::vector<std::uint8_t> burnable, const Dynamics& dynamics)
    : width_(width), height_(height), burnable_(std::move(burnable)) {
  std::array<double, 8> keep{};  // the chance of not igniting from the neighbour of each bit
  for (int b = 0; b < 8; ++b) keep[b] = 1 - spread_probability(dynamics, kDx[b], kDy[b]);
  for (int set = 0; set < 256; ++set) {
    double none = 1;
    for (int b = 0; b < 8; ++b)
      if (set >> b & 1) none *= keep[b];
    ignition_chance_[set] = 1 - none;
  }
}

FireFront FireSpread::no_fire() const {
  FireFront fire;
  fire.arrival.assign(burnable_.size(), kNeverBurns);
  fire.neighbours.assign(burnable_.size(), 0);
  return fire;
}

void FireSpread::ignite(FireFront& fire, int cell, int tick) const {
  fire.arrival[cell] = tick;
  fire.burning.push_back(cell);
  const int x = cell % width_, y = cell / width_;
  for (int b = 0; b < 8; ++b) {
    const int cx = x + kDx[b], cy = y + kDy[b];  // the cell c this one (n) borders, at c - n = (dx, dy)
    if (cx < 0 || cy < 0 || cx >= width_ || cy >= height_) continue;
    const int c = cy * width_ + cx;
    if (fire.neighbours[c] == 0 && burnable_[c] && fire.arrival[c] == kNeverBurns) fire.front.push_back(c);
    fire.neighbours[c] |= static_cast<std::uint8_t>(1u << b);
  }
}

int FireSpread::spread(FireFront& fire, std::uint64_t seed, int tick) const {
  fire.ignited.clear();
  std::size_t kept = 0;
  for (const int c : fire.front) {
    if (fire.arrival[c] != kNeverBurns) continue;  // set burning by ignite() since it joined the front
    if (fire_uniform(seed, static_cast<std::uint64_t>(tick), static_cast<std::uint64_t>(c)) <
        ignition_chance_[fire.neighbours[c]])
      fire.ignited.push_back(c);
    else
      fire.front[kept++] = c;
  }
  fire.front.resize(kept);
  for (const int c : fire.ignited) ignite(fire, c, tick);
  return static_cast<int>(fire.ignited.size());
}

}  // namespace farlab
