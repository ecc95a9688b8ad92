#pragma once

#include <vector>

#include "planners/generalist/candidate_features.h"
#include "planners/generalist/generalist_model.h"

namespace farlab {

// Complete routes from a present (PoI orders that end home) by a beam search over the model's
// log-probabilities: from each of the `width` likeliest partial routes every candidate the
// battery still allows (candidates()) is tried, and the `width` likeliest children go on; a
// child that chooses home is complete. The likeliest first; ties keep the order they were made in.
std::vector<std::vector<int>> beam_routes(const GeneralistModel& model, const PresentPaths& paths, int width);

}  // namespace farlab
