#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <string_view>

#include "sim/cell.h"
#include "sim/params.h"

namespace farlab {

// A PoI's risk class by its distance to fire (Sec. III-A).
enum class Risk : std::uint8_t { High, Moderate, Low };

inline constexpr int kRiskCount = 3;
inline constexpr std::array<Risk, kRiskCount> kAllRisks = {Risk::High, Risk::Moderate, Risk::Low};

// "HR", "MR", "LR", as the paper writes them.
std::string_view risk_name(Risk risk);

// Euclidean distance between the cell centres of `cell` and the nearest fire; infinite without fires.
double distance_to_nearest_fire(Cell cell, std::span<const Cell> fires);

// Eq. 3: HR if d <= d_high, MR if d_high < d <= d_mod, else LR.
Risk classify_risk(double distance_to_fire, const Params& params);

}  // namespace farlab
