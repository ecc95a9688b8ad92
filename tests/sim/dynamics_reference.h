#pragma once

#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "sim/scenario.h"

namespace farlab::testing {

// SPEC sections 2, 3 and 7 written out again, straight from the text and independently of sim's
// step() and FireTimeline: the fire is spread on a plain grid tick by tick as the UAV flies, not
// looked up in an arrival-time map. Only the scenario type is shared.
class ReferenceEpisode {
 public:
  struct Totals {
    int steps = 0, collisions = 0, visited = 0, lost = 0;
    double battery = 0, reward = 0;
    bool returned = false, ended = false;
  };

  explicit ReferenceEpisode(const Scenario& s) : s_(s), d_(*s.dynamics) {
    w_ = s.width;
    h_ = s.height;
    kind_.assign(w_ * h_, '.');
    for (Cell c : s.obstacles) kind_[at(c)] = 'O';
    kind_[at(s.base)] = 'B';
    fire_.assign(w_ * h_, false);
    for (Cell c : s.fires) fire_[at(c)] = true;
    pois_ = s.pois;
    state_.assign(pois_.size(), Waiting);
    uav_ = s.base;
    t_.battery = s.params.CE;
    area_ = static_cast<double>(w_ * h_);
    low_ = count_low();
  }

  bool ended() const { return t_.ended; }
  Cell uav() const { return uav_; }
  const Totals& totals() const { return t_; }
  bool burning(Cell c) const { return fire_[at(c)]; }
  Cell poi(int i) const { return pois_[i]; }
  bool lost(int i) const { return state_[i] == Lost; }

  // One step: 'N', 'E', 'S', 'W' or 'L'.
  void step(char a) {
    const Params& p = s_.params;
    double energy = p.E_base;
    double reward = -0.15 / area_;
    if (a == 'L') {
      if (uav_ == s_.base) {
        reward = 2.0 * t_.visited;
        t_.returned = t_.ended = true;
      }
    } else {
      Cell to = uav_;
      if (a == 'N') --to.y;
      if (a == 'S') ++to.y;
      if (a == 'E') ++to.x;
      if (a == 'W') --to.x;
      const bool inside = to.x >= 0 && to.y >= 0 && to.x < w_ && to.y < h_;
      if (inside && (kind_[at(to)] == 'O' || fire_[at(to)])) {
        reward = -p.G / area_;
        energy += p.beta;
        ++t_.collisions;
        if (p.terminate_on_collision) t_.ended = true;
      } else if (inside) {
        uav_ = to;
        for (std::size_t i = 0; i < pois_.size(); ++i)
          if (state_[i] == Waiting && pois_[i] == to) {
            const int risk = risk_of(pois_[i]);
            const double n_lr = std::max(low_, p.nlr_floor);
            reward = risk == 0 ? 2.0 * n_lr : risk == 1 ? n_lr : 0.5;
            if (risk == 2) --low_;
            state_[i] = Visited;
            ++t_.visited;
            energy += p.alpha;
          }
      }
    }
    ++t_.steps;
    t_.battery -= energy;
    t_.reward += reward;
    if (!t_.ended && (t_.battery <= 1e-9 || (p.max_steps && t_.steps >= *p.max_steps))) t_.ended = true;
    if (!t_.ended && t_.steps % d_.every == 0) tick();
  }

 private:
  enum PoiState { Waiting, Visited, Lost };

  int at(Cell c) const { return c.y * w_ + c.x; }

  long fire_distance2(Cell c) const {
    long best = std::numeric_limits<long>::max();
    for (int y = 0; y < h_; ++y)
      for (int x = 0; x < w_; ++x)
        if (fire_[y * w_ + x]) best = std::min(best, static_cast<long>((x - c.x) * (x - c.x) + (y - c.y) * (y - c.y)));
    return best;
  }
  // 0 HR, 1 MR, 2 LR (Eq. 3).
  int risk_of(Cell c) const {
    const long d2 = fire_distance2(c);
    if (d2 == std::numeric_limits<long>::max()) return 2;
    const double d = std::sqrt(static_cast<double>(d2));
    return d <= s_.params.d_high ? 0 : d <= s_.params.d_mod ? 1 : 2;
  }
  int count_low() const {
    int n = 0;
    for (std::size_t i = 0; i < pois_.size(); ++i)
      if (state_[i] == Waiting && risk_of(pois_[i]) == 2) ++n;
    return n;
  }

  static std::uint64_t mix(std::uint64_t x) {
    x += 0x9E3779B97F4A7C15u;
    std::uint64_t z = x;
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9u;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBu;
    return z ^ (z >> 31);
  }

  void tick() {
    ++k_;
    const int wind[8][2] = {{0, -1}, {1, -1}, {1, 0}, {1, 1}, {0, 1}, {-1, 1}, {-1, 0}, {-1, -1}};
    const int wx = wind[static_cast<int>(d_.wind_to)][0], wy = wind[static_cast<int>(d_.wind_to)][1];
    std::vector<bool> next = fire_;
    for (int y = 0; y < h_; ++y)
      for (int x = 0; x < w_; ++x) {
        const int c = y * w_ + x;
        if (fire_[c] || kind_[c] != '.') continue;
        double none = 1;
        bool any = false;
        for (int ny = y - 1; ny <= y + 1; ++ny)
          for (int nx = x - 1; nx <= x + 1; ++nx) {
            if ((nx == x && ny == y) || nx < 0 || ny < 0 || nx >= w_ || ny >= h_ || !fire_[ny * w_ + nx]) continue;
            any = true;
            const int vx = x - nx, vy = y - ny;  // from n to c
            const double cos_theta = (vx * wx + vy * wy) / (std::sqrt(static_cast<double>(vx * vx + vy * vy)) *
                                                            std::sqrt(static_cast<double>(wx * wx + wy * wy)));
            const double p_n = std::min(1.0, d_.p_burn * std::exp(d_.wind_speed * (0.045 + 0.131 * (cos_theta - 1))));
            none *= 1 - p_n;
          }
        if (!any) continue;
        const std::uint64_t hash =
            mix(mix(mix(d_.seed) ^ static_cast<std::uint64_t>(k_)) ^ static_cast<std::uint64_t>(c));
        if (static_cast<double>(hash >> 11) * 0x1.0p-53 < 1 - none) next[c] = true;
      }
    fire_ = next;
    for (std::size_t i = 0; i < pois_.size(); ++i)
      if (state_[i] == Waiting && fire_[at(pois_[i])]) {
        state_[i] = Lost;
        ++t_.lost;
      }
    if (d_.flee)
      for (std::size_t i = 0; i < pois_.size(); ++i) {
        if (state_[i] != Waiting) continue;
        const Cell from = pois_[i];
        Cell best = from;
        long far = fire_distance2(from);
        const Cell around[4] = {{from.x, from.y - 1}, {from.x + 1, from.y}, {from.x, from.y + 1}, {from.x - 1, from.y}};
        for (Cell c : around) {
          if (c.x < 0 || c.y < 0 || c.x >= w_ || c.y >= h_ || kind_[at(c)] != '.' || fire_[at(c)] || c == uav_)
            continue;
          bool taken = false;
          for (std::size_t j = 0; j < pois_.size(); ++j) taken = taken || (j != i && pois_[j] == c);
          if (taken) continue;
          if (fire_distance2(c) > far) {
            far = fire_distance2(c);
            best = c;
          }
        }
        pois_[i] = best;
      }
    low_ = count_low();
  }

  Scenario s_;
  Dynamics d_;
  int w_ = 0, h_ = 0, k_ = 0, low_ = 0;
  double area_ = 0;
  std::vector<char> kind_;
  std::vector<bool> fire_;
  std::vector<Cell> pois_;
  std::vector<PoiState> state_;
  Cell uav_;
  Totals t_;
};

}  // namespace farlab::testing
