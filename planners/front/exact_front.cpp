#include "planners/front/exact_front.h"

#include <fmt/format.h>

#include <algorithm>
#include <bit>
#include <stdexcept>

#include "planners/front/landing_bound.h"
#include "planners/front/waiting_legs.h"
#include "planners/route_flight.h"
#include "sim/grid_distances.h"

namespace farlab {

// Why the search is exact. A landing flight that is not dominated never collides, hovers or
// leaves the field: dropping such a step keeps its visits and lands sooner, with no less battery.
// So it is a sequence of legs, each from the base or a visited PoI to the next PoI it enters,
// then home; a leg that is not a shortest one among those crossing no waiting PoI can be
// shortened, which moves every later visit earlier and saves battery. What a flight can still do
// depends only on where it is and what it has visited (the field is static), so flights that
// reach the same (visited set, last PoI) differ only in their label: the steps so far and the
// sum of the HR rescue steps so far (the HR count is the set's). If one label is at most the
// other on both, every continuation of the worse flight flown after the better one visits the
// same PoIs, each HR PoI no later, and lands no later: its CR is the same, its EC no lower, its
// hr_first no higher. Dropping the worse label therefore loses no objective vector of the
// front (one equal to it stays reachable), and neither does dropping a flight whose lower bound
// (the steps so far plus the free steps home, with its visits) cannot land. At the end the
// endings with the same PoI count and HR count are compared on (steps, HR sum) alike, and the
// few survivors on all three objectives.

namespace {

struct Label {
  int steps;   // steps so far: the rescue step of the last PoI
  int hr_sum;  // the rescue steps of the HR PoIs visited so far, summed
};

// Adds a label to a state's labels unless one of them is at most it on both.
void add_label(std::vector<Label>& labels, Label l) {
  for (const Label& o : labels)
    if (o.steps <= l.steps && o.hr_sum <= l.hr_sum) return;
  std::erase_if(labels, [&](const Label& o) { return l.steps <= o.steps && l.hr_sum <= o.hr_sum; });
  labels.push_back(l);
}

// A landing flight: its steps (L included) and HR sum, and where its last label is.
struct Ending {
  int steps;
  int hr_sum;
  std::uint32_t visited;
  int last;        // node: 0 for the flight that lands at once
  int last_steps;  // the label's steps at `last`
};

// Adds an ending to a staircase of endings of one PoI count and HR count, kept by steps
// ascending and HR sum strictly descending, unless one there is at most it on both.
void add_ending(std::vector<Ending>& stair, const Ending& e) {
  const auto after =
      std::upper_bound(stair.begin(), stair.end(), e.steps, [](int steps, const Ending& x) { return steps < x.steps; });
  if (after != stair.begin() && std::prev(after)->hr_sum <= e.hr_sum) return;
  const auto first =
      std::lower_bound(stair.begin(), stair.end(), e.steps, [](const Ending& x, int steps) { return x.steps < steps; });
  auto last = first;
  while (last != stair.end() && last->hr_sum >= e.hr_sum) ++last;
  stair.insert(stair.erase(first, last), e);
}

class FrontSearch {
 public:
  FrontSearch(const Field& field, std::vector<int> candidates)
      : n_(static_cast<int>(candidates.size())), legs_(field, candidates) {
    for (int k = 0; k < n_; ++k)
      if (field.pois()[candidates[k]].risk == Risk::High) high_ |= std::uint32_t{1} << k;
    labels_.resize((std::size_t{1} << n_) * n_);
    for (int v = 0; v <= n_; ++v) most_.push_back(most_moves(field.params(), v));
  }

  // The endings of every label that can land, in staircases by PoI count and HR count.
  std::vector<std::vector<Ending>> search() {
    std::vector<std::vector<Ending>> endings((n_ + 1) * (n_ + 1));
    if (lands(0, 0)) add_ending(endings[0], {1, 0, 0, 0, 0});
    std::vector<int> leg;
    legs_.legs(0, 0, leg);
    for (int b = 0; b < n_; ++b) push(0, {0, 0}, b, leg[b + 1]);
    const std::uint32_t full = (std::uint32_t{1} << n_) - 1;
    for (std::uint32_t mask = 1; mask <= full; ++mask) {
      const int count = std::popcount(mask), hr_count = std::popcount(mask & high_);
      for (std::uint32_t in = mask; in; in &= in - 1) {
        const int last = std::countr_zero(in);
        const std::vector<Label>& here = labels_[state(mask, last)];
        if (here.empty()) continue;
        legs_.legs(mask, last + 1, leg);
        if (leg[0] >= 0)
          for (const Label& l : here)
            if (lands(l.steps + leg[0], count))
              add_ending(endings[count * (n_ + 1) + hr_count],
                         {l.steps + leg[0] + 1, l.hr_sum, mask, last + 1, l.steps});
        for (std::uint32_t open = full & ~mask; open; open &= open - 1) {
          const int next = std::countr_zero(open);
          for (const Label& l : here) push(mask, l, next, leg[next + 1]);
        }
      }
    }
    return endings;
  }

  // The PoI nodes of the flight of an ending, in visiting order.
  std::vector<int> order(const Ending& e) const {
    std::vector<int> nodes;
    std::uint32_t mask = e.visited;
    int last = e.last, steps = e.last_steps, hr_sum = e.hr_sum;
    std::vector<int> leg;
    while (last > 0) {
      nodes.push_back(last);
      const std::uint32_t rest = mask & ~(std::uint32_t{1} << (last - 1));
      const int gain = (high_ >> (last - 1) & 1) ? steps : 0;
      int previous = 0;
      for (std::uint32_t in = rest; in && previous == 0; in &= in - 1) {
        const int p = std::countr_zero(in);
        legs_.legs(rest, p + 1, leg);
        if (leg[last] < 0) continue;
        for (const Label& l : labels_[state(rest, p)])
          if (l.steps + leg[last] == steps && l.hr_sum + gain == hr_sum) {
            previous = p + 1;
            steps = l.steps;
            hr_sum = l.hr_sum;
            break;
          }
      }
      mask = rest;
      last = previous;
    }
    std::reverse(nodes.begin(), nodes.end());
    return nodes;
  }

  // The actions of the flight through `nodes`, each leg crossing no waiting PoI, then L.
  std::vector<Action> actions(const std::vector<int>& nodes) const {
    std::vector<Action> out;
    std::uint32_t visited = 0;
    int at = 0;
    for (int node : nodes) {
      legs_.fly_leg(visited, at, node, out);
      visited |= std::uint32_t{1} << (node - 1);
      at = node;
    }
    legs_.fly_leg(visited, at, 0, out);
    out.push_back(Action::Land);
    return out;
  }

  bool high(int candidate) const { return high_ >> candidate & 1; }

 private:
  bool lands(int moves, int visits) const { return moves <= most_[visits]; }
  std::size_t state(std::uint32_t mask, int last) const { return static_cast<std::size_t>(mask) * n_ + last; }

  // Extends a label of `mask` by the leg to candidate `next`, unless even the free way home
  // from there cannot land.
  void push(std::uint32_t mask, const Label& l, int next, int leg) {
    if (leg < 0) return;
    const int steps = l.steps + leg;
    if (!lands(steps + legs_.free_steps(next + 1, 0), std::popcount(mask) + 1)) return;
    add_label(labels_[state(mask | std::uint32_t{1} << next, next)], {steps, l.hr_sum + (high(next) ? steps : 0)});
  }

  int n_;
  WaitingLegs legs_;
  std::uint32_t high_ = 0;
  std::vector<std::vector<Label>> labels_;  // [mask * n + last]
  std::vector<int> most_;                   // [visits]: most_moves
};

}  // namespace

std::vector<int> front_candidates(const Field& field) {
  std::vector<int> from_base;
  grid_distances(field.width(), field.height(), field.closed(), field.base_index(), from_base);
  std::vector<int> out;
  for (int k = 0; k < field.poi_count(); ++k) {
    const int d = from_base[field.index(field.pois()[k].cell)];
    if (d >= 0 && route_lands(field.params(), 2 * d, 1)) out.push_back(k);
  }
  return out;
}

ExactFront exact_front(const Field& field) {
  if (field.dynamic())
    throw std::invalid_argument(
        "the exact front is of a static field, and this scenario's fire spreads (SPEC section 12)");
  const std::vector<int> candidates = front_candidates(field);
  const int n = static_cast<int>(candidates.size());
  if (n > kMaxFrontPois)
    throw std::invalid_argument(fmt::format(
        "the exact front takes at most {} PoIs that a landing flight can reach; this field has {}", kMaxFrontPois, n));
  FrontSearch search(field, candidates);
  const Params& p = field.params();
  const int pois = field.poi_count();

  // The endings as points, by their counts and the battery the canonical sum leaves.
  std::vector<std::pair<ObjectivePoint, Ending>> endings;
  for (const std::vector<Ending>& stair : search.search())
    for (const Ending& e : stair) {
      ObjectivePoint o;
      o.visited = std::popcount(e.visited);
      o.steps = e.steps;
      o.coverage = pois == 0 ? 1.0 : static_cast<double>(o.visited) / pois;
      o.battery_left = std::max(0.0, p.CE - (e.steps * p.E_base + o.visited * p.alpha));
      o.energy = o.battery_left / p.CE;
      o.hr_step_sum = e.hr_sum;
      for (std::uint32_t in = e.visited; in; in &= in - 1) o.hr_visited += search.high(std::countr_zero(in));
      o.returned = true;
      endings.emplace_back(o, e);
    }

  ExactFront front;
  for (std::size_t i = 0; i < endings.size(); ++i) {
    const ObjectivePoint& o = endings[i].first;
    bool kept = true;
    for (std::size_t j = 0; j < endings.size() && kept; ++j)
      kept = !dominates(endings[j].first, o) && !(j < i && same_objectives(endings[j].first, o));
    if (!kept) continue;
    FrontPoint point;
    point.actions = search.actions(search.order(endings[i].second));
    point.point = objective_point(replay(field, point.actions));
    const ObjectivePoint& flown = point.point;
    if (!flown.returned || flown.visited != o.visited || flown.steps != o.steps || flown.hr_step_sum != o.hr_step_sum ||
        flown.hr_visited != o.hr_visited)
      throw std::logic_error("exact_front: a front flight's replay differs from its search");
    front.hr_objective = front.hr_objective || o.hr_visited > 0;
    front.points.push_back(std::move(point));
  }
  std::sort(front.points.begin(), front.points.end(), [](const FrontPoint& a, const FrontPoint& b) {
    // Two front points of one PoI count and length would be one point: the order is total.
    if (a.point.visited != b.point.visited) return a.point.visited > b.point.visited;
    return a.point.steps < b.point.steps;
  });
  return front;
}

}  // namespace farlab
