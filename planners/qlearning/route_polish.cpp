#include "planners/qlearning/route_polish.h"

#include <algorithm>
#include <limits>

#include "planners/route_flight.h"
#include "planners/route_moves.h"
#include "planners/route_perturbation.h"

namespace farlab {

FlownFlight fly_flight(const Field& field, std::span<const Action> actions, const RewardWeights& weights) {
  FlownFlight out;
  EpisodeState s = start_episode(field);
  for (Action a : actions) {
    if (s.done()) break;
    const StepResult r = step(field, s, a);
    out.actions.push_back(a);
    out.reward += weights.of(r);
    if (r.poi >= 0) out.poi_order.push_back(r.poi);
  }
  out.landed = s.end == EpisodeEnd::Landed;
  return out;
}

namespace {

constexpr double kNever = -std::numeric_limits<double>::infinity();
// Rewards are sums of a few hundred terms: less than this apart they are the same.
constexpr double kTie = 1e-9;

// The iterated local search over PoI orders. Candidate orders are screened by the reward their
// flight would earn on shortest legs that meet no other PoI (cheap: a sum over the order), and
// only those that would beat the current flight are flown; flying decides.
class OrderSearch {
 public:
  OrderSearch(const Field& field, const FlightPaths& paths, const RewardWeights& weights, FlownFlight start, int budget)
      : f_(field), paths_(paths), weights_(weights), current_(start), best_(std::move(start)), budget_(budget) {
    for (const Poi& poi : f_.pois()) cell_.push_back(f_.index(poi.cell));
  }

  FlownFlight run(int restarts, Rng& rng) {
    fly(current_.poi_order);  // the learner's own order on shortest legs
    climb();
    // The first restart builds an order from none (greedy insertion, then the moves), for
    // where the learner's order sits in a basin the kicks do not leave; the others kick the best.
    for (int r = 0; r < restarts && budget_ > 0; ++r) {
      const std::vector<int> start =
          r == 0 || best_.poi_order.empty() ? std::vector<int>{} : perturbed(best_.poi_order, rng);
      current_ = fly_flight(f_, route_actions(f_, paths_, start), weights_);
      --budget_;
      climb();
    }
    return std::move(best_);
  }

 private:
  // The reward of the order's flight on shortest legs that meet no other PoI; kNever if it would not land.
  double modelled(const std::vector<int>& order) const {
    const Params& p = f_.params();
    int at = f_.base_index(), length = 0, low = f_.count(Risk::Low);
    const double blind = f_.blind_reward() * weights_.weight_step;
    double reward = 0;
    for (int poi : order) {
      const int d = paths_.steps(at, poi);
      if (d <= 0) return kNever;
      length += d;
      const Risk risk = f_.pois()[poi].risk;
      reward += (d - 1) * blind + visit_reward(p, risk, low) * weights_.visit(risk);
      if (risk == Risk::Low) --low;
      at = cell_[poi];
    }
    const int home = paths_.steps(at, -1);
    if (home < 0 || !route_lands(p, length + home, static_cast<int>(order.size()))) return kNever;
    return reward + home * blind + 2.0 * static_cast<double>(order.size());
  }

  // Improving moves from the current flight until none is left.
  void climb() {
    for (std::vector<int> order = current_.poi_order; budget_ > 0 && improve(order);) order = current_.poi_order;
  }

  // Flies the order's flight and moves on to it if it lands with a higher reward than the current one.
  bool fly(const std::vector<int>& order) {
    --budget_;
    FlownFlight flown = fly_flight(f_, route_actions(f_, paths_, order), weights_);
    if (!flown.landed || flown.reward <= current_.reward + kTie) return false;
    current_ = std::move(flown);
    if (current_.reward > best_.reward + kTie) best_ = current_;
    return true;
  }

  // One improving move from `order` (first improvement), flown and kept; false at a local optimum.
  bool improve(const std::vector<int>& order) {
    const double current = modelled(order);
    const auto better = [&](const std::vector<int>& trial) {
      return budget_ > 0 && modelled(trial) > current + kTie && fly(trial);
    };
    const int n = static_cast<int>(order.size());
    std::vector<bool> in(f_.poi_count(), false);
    for (int poi : order) in[poi] = true;
    std::vector<int> trial;
    // Insert a PoI the flight leaves out.
    for (int poi = 0; poi < f_.poi_count(); ++poi)
      for (int at = 0; at <= n && !in[poi]; ++at) {
        trial = order;
        trial.insert(trial.begin() + at, poi);
        if (better(trial)) return true;
      }
    // Drop one PoI, alone (a flight that does not land) or to make room for others.
    for (int i = 0; i < n; ++i) {
      trial = order;
      trial.erase(trial.begin() + i);
      if (better(trial)) return true;
      if (fill(trial, in) && better(trial)) return true;
    }
    // 2-opt: reverse order[i..j].
    for (int i = 0; i < n; ++i)
      for (int j = i + 1; j < n; ++j) {
        trial = order;
        std::reverse(trial.begin() + i, trial.begin() + j + 1);
        if (better(trial)) return true;
      }
    // Or-opt: move a segment of 1 to 3 PoIs elsewhere, either way round.
    for (int len = 1; len <= 3; ++len)
      for (int i = 0; i + len <= n; ++i)
        for (int at = 0; at <= n - len; ++at)
          for (bool reversed : {false, true}) {
            if (at == i && !reversed) continue;
            trial = segment_moved(order, i, len, at, reversed);
            if (better(trial)) return true;
          }
    return false;
  }

  // Inserts PoIs `in` leaves out where they pay most, while one pays; whether any did.
  bool fill(std::vector<int>& order, std::vector<bool> in) const {
    bool any = false;
    for (double now = modelled(order);;) {
      int best_poi = -1, best_at = 0;
      double best = now + kTie;
      for (int poi = 0; poi < f_.poi_count(); ++poi) {
        if (in[poi]) continue;
        for (int at = 0; at <= static_cast<int>(order.size()); ++at) {
          order.insert(order.begin() + at, poi);
          if (const double r = modelled(order); r > best) {
            best = r;
            best_poi = poi;
            best_at = at;
          }
          order.erase(order.begin() + at);
        }
      }
      if (best_poi < 0) return any;
      order.insert(order.begin() + best_at, best_poi);
      in[best_poi] = true;
      now = best;
      any = true;
    }
  }

  const Field& f_;
  const FlightPaths& paths_;
  const RewardWeights& weights_;
  std::vector<int> cell_;  // of each PoI
  FlownFlight current_;
  FlownFlight best_;  // the best flight that lands, or the start
  int budget_;
};

}  // namespace

FlownFlight polish_flight(const Field& field, const FlightPaths& paths, std::span<const Action> flight,
                          const PolishBudget& budget, Rng& rng, const RewardWeights& weights) {
  return OrderSearch(field, paths, weights, fly_flight(field, flight, weights), budget.flights)
      .run(budget.restarts, rng);
}

}  // namespace farlab
