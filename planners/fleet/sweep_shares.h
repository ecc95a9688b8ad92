#pragma once

#include <vector>

#include "sim/field.h"

namespace farlab {

// The PoIs of a field cut into `k` shares by a sweep around the base (Gillett and Miller's sweep
// for vehicle routing): ordered by their bearing from the base, cut at the widest empty bearing,
// then into k runs of consecutive PoIs as equal in number as can be (the first ones one larger).
// Each share is a sector of its own, so UAVs flying their shares seldom cross. Indices ascending
// within a share; a share may be empty when there are fewer PoIs than UAVs.
std::vector<std::vector<int>> sweep_shares(const FieldDefinition& field, int k);

}  // namespace farlab
