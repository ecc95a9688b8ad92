#include "planners/nn/pinned_blocking.h"

#include <Eigen/Core>

namespace farlab::nn {

void pin_product_blocking() {
  // Those of a common x86-64 core. Only L1 moves the sums; L2 and L3 move only which block of the
  // result is computed first.
  static const bool pinned = [] {
    Eigen::setCpuCacheSizes(32 * 1024, 1024 * 1024, 32 * 1024 * 1024);
    return true;
  }();
  (void)pinned;
}

}  // namespace farlab::nn
