#include "planners/generalist/route_beam.h"

#include <algorithm>

namespace farlab {

namespace {

struct Partial {
  Decision decision;
  std::vector<int> order;
  double log_probability = 0;
};

struct Child {
  int parent = 0;
  int row = 0;
  int poi = -1;
  double log_probability = 0;
};

}  // namespace

std::vector<std::vector<int>> beam_routes(const GeneralistModel& model, const PresentPaths& paths, int width) {
  std::vector<std::pair<double, std::vector<int>>> complete;
  std::vector<Partial> open = {{Decision::of(paths.present()), {}, 0}};
  std::vector<Candidates> options;
  std::vector<Child> children;
  while (!open.empty()) {
    options.clear();
    children.clear();
    for (int k = 0; k < static_cast<int>(open.size()); ++k) {
      options.push_back(candidates(paths, open[k].decision));
      const Eigen::VectorXd logp = model.log_policy(options.back().features);
      for (int row = 0; row < options.back().size(); ++row)
        children.push_back({k, row, options.back().pois[row], open[k].log_probability + logp[row]});
    }
    std::stable_sort(children.begin(), children.end(),
                     [](const Child& a, const Child& b) { return a.log_probability > b.log_probability; });
    if (static_cast<int>(children.size()) > width) children.resize(static_cast<std::size_t>(width));
    std::vector<Partial> next;
    for (const Child& c : children) {
      const Partial& parent = open[c.parent];
      if (c.poi < 0) {
        complete.emplace_back(c.log_probability, parent.order);
        continue;
      }
      Partial& p = next.emplace_back(Partial{after(paths, parent.decision, options[c.parent], c.row), parent.order,
                                             c.log_probability});
      p.order.push_back(c.poi);
    }
    open = std::move(next);
  }
  std::stable_sort(complete.begin(), complete.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  std::vector<std::vector<int>> routes;
  for (auto& [logp, order] : complete) routes.push_back(std::move(order));
  return routes;
}

}  // namespace farlab
