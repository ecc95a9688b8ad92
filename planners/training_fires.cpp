#include "planners/training_fires.h"

#include "sim/fire_realisation.h"

namespace farlab {

TrainingFires::TrainingFires(std::shared_ptr<const Field> field, std::uint64_t seed, bool fresh, int pool)
    : field_(std::move(field)),
      seed_(seed),
      fresh_(fresh && field_->dynamic()),
      pool_(static_cast<std::size_t>(pool)) {}

std::shared_ptr<const Field> TrainingFires::of_episode(std::uint64_t episode) {
  if (!fresh_) return field_;
  const auto draw = [&](std::uint64_t k) {
    return std::make_shared<const Field>(fire_realisation(*field_, training_fire_seed(seed_, k)));
  };
  if (pool_.empty()) return draw(episode);
  // Compiling a realisation costs several episodes' worth of flight (its fire timeline): a pool
  // keeps the cost per episode that of the flight.
  std::shared_ptr<const Field>& pooled = pool_[episode % pool_.size()];
  if (!pooled) pooled = draw(episode % pool_.size());
  return pooled;
}

}  // namespace farlab
