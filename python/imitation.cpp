#include <pybind11/numpy.h>

#include <cstdint>
#include <cstring>
#include <vector>

#include "planners/generalist/candidate_features.h"
#include "planners/generalist/generalist_training.h"
#include "python/bindings.h"
#include "python/python_values.h"
#include "sim/scenario_file.h"

namespace farlab::python {

namespace {

template <typename T>
py::array_t<T> vector_array(const std::vector<T>& values) {
  py::array_t<T> out(static_cast<py::ssize_t>(values.size()));
  if (!values.empty()) std::memcpy(out.mutable_data(), values.data(), values.size() * sizeof(T));
  return out;
}

}  // namespace

// The generalist's training data (docs/generalist.md) for users who train their own in PyTorch:
// the fields `farlab-headless train-generalist --seed S` draws, in its order, and at each PoI
// choice along the exact oracle's route the candidates' features and the oracle's choice.
void bind_imitation(py::module_& m) {
  m.def("imitation_batch", [](py::handle fields, py::handle seed, py::handle exact_limit) {
    const int count = int_argument(fields, "fields", 1, 1'000'000);
    const int limit = int_argument(exact_limit, "exact_limit", 1, 20);
    Rng rng(seed_argument(seed));
    py::list scenarios;
    std::vector<double> features;
    std::vector<std::int64_t> decision_of_row, chosen, field_of_decision;
    for (int i = 0; i < count; ++i) {
      // The oracle takes up to tens of milliseconds a field: Ctrl-C must not wait for the batch.
      if (PyErr_CheckSignals() != 0) throw py::error_already_set();
      const Scenario scenario = training_scenario(rng);
      for (const ImitationSample& sample : imitation_samples(Field(scenario), limit)) {
        const auto decision = static_cast<std::int64_t>(chosen.size());
        for (Eigen::Index r = 0; r < sample.features.rows(); ++r) {
          for (Eigen::Index c = 0; c < sample.features.cols(); ++c) features.push_back(sample.features(r, c));
          decision_of_row.push_back(decision);
        }
        chosen.push_back(sample.chosen);
        field_of_decision.push_back(i);
      }
      scenarios.append(to_python(scenario_to_json(scenario)));
    }
    py::array_t<double> rows(
        {static_cast<py::ssize_t>(decision_of_row.size()), static_cast<py::ssize_t>(kFeatureCount)});
    if (!features.empty()) std::memcpy(rows.mutable_data(), features.data(), features.size() * sizeof(double));
    py::tuple names(kFeatureCount);
    for (int k = 0; k < kFeatureCount; ++k) names[k] = py::str(std::string(feature_names()[k]));
    return py::dict(py::arg("scenarios") = scenarios, py::arg("feature_names") = names, py::arg("features") = rows,
                    py::arg("decision") = vector_array(decision_of_row), py::arg("chosen") = vector_array(chosen),
                    py::arg("field") = vector_array(field_of_decision));
  });
}

}  // namespace farlab::python
