#include "planners/generalist/generalist_params.h"

namespace farlab {

const ParameterSchema<GeneralistParams>& generalist_parameters() {
  using P = GeneralistParams;
  static const ParameterSchema<GeneralistParams> schema{
      {"beam",
       "the beam search's width over the model's routes; every complete route is flown and the best by the oracle's "
       "order is kept",
       &P::beam, 1, 256},
      {"replan",
       "on a static field, plan again from every present instead of flying the flight planned from the start",
       &P::replan},
  };
  return schema;
}

std::vector<PlannerPreset> generalist_presets() {
  return {{"beam",
           "not trained on the field: one model trained beforehand on other fields (imitating the oracle) scores the "
           "next PoI, a beam of 8 routes, the best flown",
           {}},
          {"wide",
           "not trained on the field: the shipped model's routes by a beam of 32, every one flown and the best kept "
           "(slower, for fields of many PoIs)",
           {{"beam", 32}}},
          {"greedy",
           "not trained on the field: the shipped model's likeliest next PoI at every choice, one route, no search",
           {{"beam", 1}}}};
}

}  // namespace farlab
