#include "planners/oracle/route_problem.h"

#include "planners/oracle/priority_order.h"
#include "planners/route_flight.h"
#include "sim/episode.h"
#include "sim/grid_distances.h"

namespace farlab {

RouteProblem::RouteProblem(const Field& f) : field(&f) {
  std::vector<int> from_base;
  grid_distances(f.width(), f.height(), f.closed(), f.base_index(), from_base);

  for (int k = 0; k < f.poi_count(); ++k) {
    const int d = from_base[f.index(f.pois()[k].cell)];
    if (d >= 0 && lands(2 * d, 1)) candidates.push_back(k);
  }
  std::vector<int> cells = {f.base_index()};
  for (int k : candidates) cells.push_back(f.index(f.pois()[k].cell));
  distance.assign(cells.size(), std::vector<int>(cells.size()));
  std::vector<int> d;
  for (std::size_t a = 0; a < cells.size(); ++a) {
    grid_distances(f.width(), f.height(), f.closed(), cells[a], d);
    for (std::size_t b = 0; b < cells.size(); ++b) distance[a][b] = d[cells[b]];
  }
}

bool RouteProblem::lands(int length, int visits) const { return route_lands(field->params(), length, visits); }

int RouteProblem::length(const std::vector<int>& order) const {
  int total = 0, at = 0;
  for (int node : order) {
    total += distance[at][node];
    at = node;
  }
  return total + distance[at][0];
}

bool respects_priority(const RouteProblem& problem, const std::vector<int>& order) {
  return higher_classes_first(1, problem.node_count(), order, [&](int node) { return problem.risk(node); });
}

}  // namespace farlab
