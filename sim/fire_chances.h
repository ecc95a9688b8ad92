#pragma once

#include <vector>

namespace farlab {

class Forecast;

// What a forecast says of the fire some ticks ahead, as plain numbers: the renderer draws them
// and the window lists them without knowing how a forecast is made (as CellOverlay stands
// between planners and render).
struct FireChances {
  int ticks = 0;    // how far ahead: the present's tick plus this many
  int members = 0;  // the forecast's members, for a legend to say how sure the shares are
  // Per cell (FieldDefinition::index): the share of members in which it burns by then, 1 for a
  // cell burning now, 0 for obstacles, the base and no-fly cells.
  std::vector<double> burning;
  // Per PoI: the share of members in which it is lost by then; NaN for a PoI not waiting now.
  std::vector<double> lost;
};

// The forecast's chances at its horizon, forecast.ticks() ticks after the present. The fire
// never goes out (SPEC section 7), so burning by then is burning at some tick within them.
FireChances fire_chances(const Forecast& forecast);

}  // namespace farlab
