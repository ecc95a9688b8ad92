#include "planners/oracle/route_return.h"

#include <algorithm>

namespace farlab {

RouteReturn::RouteReturn(const RouteProblem& problem) : problem_(problem), low_(problem.field->count(Risk::Low)) {}

std::uint32_t RouteReturn::visit_halves(int node, int low_visited) const {
  const auto n_lr = static_cast<std::uint32_t>(std::max(low_ - low_visited, problem_.field->params().nlr_floor));
  switch (problem_.risk(node)) {
    case Risk::High: return 4 * n_lr;
    case Risk::Moderate: return 2 * n_lr;
    case Risk::Low: break;
  }
  return 1;
}

double RouteReturn::of(std::uint32_t halves, int visits, int length) const {
  return 0.5 * halves + 2.0 * visits + problem_.field->blind_reward() * (length - visits);
}

double RouteReturn::of(const std::vector<int>& order, int length) const {
  std::uint32_t halves = 0;
  int low_visited = 0;
  for (int node : order) {
    halves += visit_halves(node, low_visited);
    low_visited += problem_.risk(node) == Risk::Low;
  }
  return of(halves, static_cast<int>(order.size()), length);
}

}  // namespace farlab
