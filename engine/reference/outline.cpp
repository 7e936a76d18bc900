#include "reference/outline.h"

#include "util/outline_rule.h"
#include "util/pi.h"

#include <cmath>

namespace gbr::reference {

OutlineRule OutlineRule::make(const Outline& outline, int samples, bool orthographic) {
    OutlineRule rule;
    rule.width_ = outlineWidthPixels(outline.width_px * double(samples));
    rule.orthographic_ = orthographic;
    rule.depth_threshold_ = kOutlineDepthThreshold;
    rule.crease_cos_ = std::cos(kOutlineCreaseDegrees * kPi / 180.0);
    rule.near_side_ = kOutlineNearSideFactor;
    rule.color_ = outline.color;
    return rule;
}

}  // namespace gbr::reference
