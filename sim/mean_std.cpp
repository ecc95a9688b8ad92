#include "sim/mean_std.h"

#include <cmath>

namespace farlab {

MeanStd mean_std(std::span<const double> values) {
  MeanStd m;
  for (double x : values) m.mean += x;
  m.mean /= static_cast<double>(values.size());
  if (values.size() > 1) {
    double squares = 0;
    for (double x : values) squares += (x - m.mean) * (x - m.mean);
    m.std = std::sqrt(squares / static_cast<double>(values.size() - 1));
  }
  return m;
}

}  // namespace farlab
