#include "util/shading_constants.h"

#include <cmath>
#include <cstdio>
#include <numbers>

namespace gbr {

std::string shadingConstantsGlsl() {
    std::string out =
        "// Generated from engine/util/shading_constants.h (shadingConstantsGlsl): edit there.\n";
    for (const SharedShadingConstant& c : kSharedShadingConstants) {
        char value[32];
        std::snprintf(value, sizeof value, "%.9g", double(float(c.value)));
        std::string literal = value;
        if (literal.find_first_of(".e") == std::string::npos) literal += ".0";
        out += "const float " + std::string(c.glsl_name) + " = " + literal + ";\n";
    }
    return out;
}

double oneMinusCosDegrees(double deg) {
    constexpr double kRadians = std::numbers::pi / 180.0;
    if (deg >= 60.0) return 1.0 - std::sin((90.0 - deg) * kRadians);
    const double half_sine = std::sin(0.5 * deg * kRadians);
    return 2.0 * half_sine * half_sine;
}

}  // namespace gbr
