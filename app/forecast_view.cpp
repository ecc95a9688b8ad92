#include "app/forecast_view.h"

#include <stdexcept>

#include "sim/present.h"

namespace farlab::app {

ForecastView::ForecastView()
    : job_([](const Ask& ask) -> std::optional<FireChances> {
        try {
          return fire_chances(forecast_fire(Present(*ask.field, ask.state), ask.request));
        } catch (const std::invalid_argument&) {
          return std::nullopt;  // a static field or a bad request: nothing to draw, as the window then offers none
        }
      }) {}

}  // namespace farlab::app
