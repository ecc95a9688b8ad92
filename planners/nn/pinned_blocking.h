#pragma once

namespace farlab::nn {

// Eigen splits a matrix product's inner dimension into blocks sized by the L1 data cache it asks
// the processor for (32 KiB on most cores, 48 KiB on recent ones), and the split changes the order
// of the sums, hence the bits of every product of more than a few hundred terms. Planning with
// the same sizes everywhere gives the same products on every machine. Idempotent, thread-safe.
void pin_product_blocking();

}  // namespace farlab::nn
