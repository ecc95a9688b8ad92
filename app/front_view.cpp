#include "app/front_view.h"

#include <stdexcept>

namespace farlab::app {

FrontView::FrontView()
    : job_([](const std::shared_ptr<const Field>& field) -> std::optional<FrontAnswer> {
        try {
          return FrontAnswer{field_front(*field), {}};
        } catch (const std::invalid_argument& e) {
          return FrontAnswer{std::nullopt, e.what()};
        }
      }) {}

}  // namespace farlab::app
