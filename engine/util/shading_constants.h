// The numeric constants of the shading model that the GLSL and the C++ both use: the one
// place they are written. The C++ reads them from here (the double-precision reference, the
// GPU light record, the light bounds); the GLSL gets them from `#include
// "generated/shading_constants.glsl"`, which shader assembly (engine/gl/shader_source.cpp)
// answers with shadingConstantsGlsl() below: one `const float GBR_NAME = value;` line per entry
// of kSharedShadingConstants, the value rounded to float and printed so that it reads back as
// exactly that float. No GL here.
//
// Names: kCamelCase in C++, GBR_UPPER_CASE in GLSL (the shaders' convention for everything
// that comes from outside them, like the variant and binding defines). A constant that only
// one side uses stays in that side's file.
#pragma once

#include <limits>
#include <string>

namespace gbr {

// GpuLight.attenuation_one_minus_cos_inner.w (and the reference's one_minus_cos_inner) for a
// spot without a smooth cone: use the exponent. 1 - cos of any real angle is in [0, 2), and an
// inner angle is below the cutoff, so 1 - cos(inner) < 1: 2 is never a real value.
inline constexpr double kUseExponent = 2.0;
// The floor of D(d) = max(a + b d + c d^2, 1e-8), SPEC 4.1: 1 / D is at most 1e8, always finite.
inline constexpr double kMinAttenuation = 1e-8;
// Below this squared length a vector is treated as zero and never normalised (SPEC 4.3).
inline constexpr double kMinSquaredLength = 1e-30;
// The largest finite float: where every product of the shading saturates (SPEC 4.3).
inline constexpr double kMaxFloat = double(std::numeric_limits<float>::max());
// SPEC 4.1: a light within kOnThePoint (1 + |p - e|) of the shaded point p lies on it, within
// the precision of the positions, and shines straight onto it (l = -n, D = D(0)).
inline constexpr double kOnThePoint = 1e-6;
// dot(-l, n) at or below this counts as "light behind the surface". SPEC 4.2's gate is at 0,
// but a light lying in the surface's plane gives dot(-l, n) = +-1e-8 after float rounding of
// shading-space positions, and the gate then lets the full highlight through on one side (for
// shininess 0 it is k_s I). Below 1e-6 the diffuse term is below 1e-6 of its peak anyway.
inline constexpr double kMinCosIncidence = 1e-6;
// The smallest width cos(inner) - cos(cutoff) of the smooth cone's ramp, SPEC 4.1's
// max(1e-3, ...): an inner angle at (or beyond) the cutoff gives a steep ramp, not 0 / 0.
inline constexpr double kMinSmoothConeWidth = 1e-3;
// The compact G-buffer's octahedral normal: each coordinate in [-1, 1] stored as an integer
// 0 .. 2 kOctahedralScale, so that 0 is exact (steps of 1 / 32767).
inline constexpr double kOctahedralScale = 32767.0;

// glTF metallic-roughness to Phong (scene/metallic_roughness.h, shaders/common/metallic_roughness.glsl,
// docs/gltf.md): glTF's fixed reflectance of non-metals, the floor of the lobe's alpha = r^2,
// and the largest Phong exponent the rule gives.
inline constexpr double kDielectricF0 = 0.04;
inline constexpr double kMinRoughnessAlpha = 1e-3;
inline constexpr double kMaxRoughnessShininess = 1024.0;

// One constant as the GLSL sees it.
struct SharedShadingConstant {
    const char* glsl_name;
    double value;  // rounded to float for the GLSL
};

// Every constant above, in the order the generated GLSL declares them. A constant missing
// here is missing from the GLSL too, so a shader that uses it fails to compile.
inline constexpr SharedShadingConstant kSharedShadingConstants[] = {
    {"GBR_USE_EXPONENT", kUseExponent},
    {"GBR_MIN_ATTENUATION", kMinAttenuation},
    {"GBR_MIN_SQUARED_LENGTH", kMinSquaredLength},
    {"GBR_MAX_FLOAT", kMaxFloat},
    {"GBR_ON_THE_POINT", kOnThePoint},
    {"GBR_MIN_COS_INCIDENCE", kMinCosIncidence},
    {"GBR_MIN_SMOOTH_CONE_WIDTH", kMinSmoothConeWidth},
    {"GBR_OCT_SCALE", kOctahedralScale},
    {"GBR_DIELECTRIC_F0", kDielectricF0},
    {"GBR_MIN_ROUGHNESS_ALPHA", kMinRoughnessAlpha},
    {"GBR_MAX_ROUGHNESS_SHININESS", kMaxRoughnessShininess},
};

// The GLSL text of "generated/shading_constants.glsl": a comment naming this header, then
// `const float NAME = VALUE;` per constant, VALUE printed with 9 significant digits (enough
// for any float to read back exactly) and always with a '.' or an exponent, so GLSL parses a
// float.
std::string shadingConstantsGlsl();

// 1 - cos(deg) in double without cancellation: 2 sin^2(deg / 2) below 60 degrees (where
// float(cos) would round to 1 below 0.014 degrees), 1 - sin(90 - deg) from 60 on (90 - deg is
// exact there, so 90 degrees gives exactly 1, where 1 - cos(pi / 2) would round to
// 1 - 1.1e-16 and exclude cos_phi = 0 from a 90-degree cone). What a spot cone compares, on
// the GPU (the light record) and in the reference alike.
double oneMinusCosDegrees(double deg);

}  // namespace gbr
