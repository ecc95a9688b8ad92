#pragma once

#include <initializer_list>
#include <memory>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

#include "planners/parameter_spec.h"
#include "planners/shield_params.h"

namespace farlab {

// A planner's parameter struct bound by name: each parameter is written once (name, member,
// range, doc), its default is the member's default (Box2D's b2DefaultWorldDef), and complete
// PlannerValues turn back into the struct the planner runs on. The spec ends with the
// parameters every planner has, its flights' way-home shield (ShieldParams), written once here
// so that no planner kind, built in or added later, goes without them.
template <typename Params>
class ParameterSchema {
 public:
  struct Binding {
    std::string name;
    std::string doc;
    std::variant<double Params::*, int Params::*, bool Params::*> member;
    double min = 0;  // inclusive; a flag's range is 0..1
    double max = 1;
  };

  ParameterSchema(std::initializer_list<Binding> bindings) : ParameterSchema(std::vector<Binding>(bindings)) {}
  explicit ParameterSchema(std::vector<Binding> bindings) : bindings_(std::move(bindings)) {
    auto spec = std::make_shared<ParameterSpecs>();
    static const Params defaults{};  // static: its padding is zero, which GCC otherwise warns of
    for (const Binding& b : bindings_)
      spec->push_back(
          {b.name, b.doc, std::visit([&](auto m) { return ParameterValue(defaults.*m); }, b.member), b.min, b.max});
    spec->insert(spec->end(), shield_parameter_specs().begin(), shield_parameter_specs().end());
    spec_ = std::move(spec);
  }

  const std::shared_ptr<const ParameterSpecs>& spec() const { return spec_; }

  // The struct holding `values`; throws std::invalid_argument for values of another spec.
  Params params(const PlannerValues& values) const {
    if (&values.spec() != spec_.get())
      throw std::invalid_argument(values.planner() + ": values of another planner's parameters");
    Params p;
    for (std::size_t i = 0; i < bindings_.size(); ++i)
      std::visit([&](auto m) { p.*m = std::get<std::remove_reference_t<decltype(p.*m)>>(values.values()[i]); },
                 bindings_[i].member);
    return p;
  }

 private:
  std::vector<Binding> bindings_;
  std::shared_ptr<const ParameterSpecs> spec_;
};

}  // namespace farlab
