#pragma once

#include <array>
#include <bit>
#include <cstdint>

#include "sim/scenario.h"

namespace farlab {

// The set of visited PoIs, by PoI index. Fixed size (kMaxPois bits) so an episode
// state is a flat value that rollouts copy without allocating.
class PoiSet {
 public:
  static constexpr int kWords = kMaxPois / 64;

  bool contains(int poi) const { return (words_[poi >> 6] >> (poi & 63)) & 1u; }
  void insert(int poi) { words_[poi >> 6] |= std::uint64_t{1} << (poi & 63); }
  void erase(int poi) { words_[poi >> 6] &= ~(std::uint64_t{1} << (poi & 63)); }
  int size() const {
    int n = 0;
    for (auto w : words_) n += std::popcount(w);
    return n;
  }
  bool empty() const { return size() == 0; }
  // The PoIs of this set that are not in `other`.
  PoiSet minus(const PoiSet& other) const {
    PoiSet out;
    for (int i = 0; i < kWords; ++i) out.words_[i] = words_[i] & ~other.words_[i];
    return out;
  }
  // The PoIs of either set.
  PoiSet plus(const PoiSet& other) const {
    PoiSet out;
    for (int i = 0; i < kWords; ++i) out.words_[i] = words_[i] | other.words_[i];
    return out;
  }
  const std::array<std::uint64_t, kWords>& words() const { return words_; }

  friend bool operator==(const PoiSet&, const PoiSet&) = default;

 private:
  std::array<std::uint64_t, kWords> words_{};
};

}  // namespace farlab
