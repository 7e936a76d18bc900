// pi, defined once for every module (the double nearest to it, as std::numbers::pi).
#pragma once

#include <numbers>

namespace gbr {

inline constexpr double kPi = std::numbers::pi;

}  // namespace gbr
