// Function-by-function parity of the GLSL shading code with its C++ twin. Each function of
// shaders/common/shading.glsl (and metallic_roughness.glsl, and gbuffer.glsl's compact
// encodings) runs in a compute shader over a table of inputs, ordinary ones and the hostile
// ones of SPEC 4.3 (huge and tiny intensities, zero and degenerate vectors, lights on the point,
// cones of 0 and 90 degrees and 0.001 degrees, exponents 0 and 1e4 and FLT_MAX), and its result
// is compared with the double-precision function of engine/reference/shading.h (or the C++ the
// GLSL mirrors: scene/metallic_roughness.h, image/tonemap.h) on the same float inputs. The GLSL
// is the renderer's own: the harness below only #includes the files, and shader assembly
// (engine/gl/shader_source.h) resolves them as it does for every pass.
//
// Tolerances are for float against double and are written per function, in units of
// u = 2^-24 (float's unit roundoff), with the reason beside each. Decisions (gates, bands,
// the on-the-point rule, cone edges) must agree exactly, except for inputs within float
// rounding of their threshold, where either side may go either way: such a case counts as "on
// a decision boundary" and only its finiteness is checked; at most a tenth of a table may be.
// Results below FLT_MIN may be flushed to zero (llvmpipe and many GPUs do), so every tolerance
// has an absolute floor of FLT_MIN.
//
// Every table must be able to fail: the GL results are judged a second time against the C++
// function on deliberately perturbed inputs, and that must break the tolerance somewhere.
#include "support/gl_test_support.h"

#include "frame/shader_variant.h"
#include "gl/buffer.h"
#include "gl/program.h"
#include "gl/shader_source.h"
#include "image/tonemap.h"
#include "lighting/gpu_tables.h"
#include "passes/bindings.h"
#include "reference/shading.h"
#include "scene/metallic_roughness.h"
#include "util/shading_constants.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cfloat>
#include <cstdio>
#include <functional>
#include <limits>
#include <numbers>
#include <optional>
#include <random>
#include <set>

namespace gbr::test {
namespace {

constexpr double kU = 0x1.0p-24;  // float's unit roundoff
constexpr double kFloatMin = FLT_MIN;
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
constexpr float kFloatInf = std::numeric_limits<float>::infinity();
// The eye and the cutoff EPS of the frame uniforms the harness runs with (4.1's on-the-point
// rule and 4.4's cutoff read them).
const glm::vec3 kEye(0.25f, 1.5f, 4.0f);
constexpr float kCutoff = 1e-3f;

// The functions the harness can run; the values reach the GLSL as PARITY_<NAME> defines.
#define GBR_PARITY_FUNCTIONS(X) \
    X(CONSTANTS)                \
    X(SATURATED_PRODUCT)        \
    X(ONE_MINUS_COS_BETWEEN)    \
    X(LOG_OF_ONE_MINUS)         \
    X(POW_OF_ONE_MINUS)         \
    X(DISTANCE_FALLOFF)         \
    X(RANGE_WINDOW)             \
    X(SPOT_CONE)                \
    X(LIGHT_ON_THE_POINT)       \
    X(TRAVEL_DIRECTION)         \
    X(ADD_DIRECT_LIGHT)         \
    X(ADD_LOCAL_LIGHT)          \
    X(FINITE_RADIANCE)          \
    X(WITH_METALLIC_ROUGHNESS)  \
    X(ENVIRONMENT_TERM)         \
    X(OCT_DECODE)               \
    X(OCT_ENCODE)               \
    X(ENCODE_COLOR)             \
    X(DECODE_COLOR)             \
    X(ENCODE_UNORM)
enum class Fn : unsigned {
#define GBR_PARITY_ENUM(name) name,
    GBR_PARITY_FUNCTIONS(GBR_PARITY_ENUM)
#undef GBR_PARITY_ENUM
};

// Each case: eight vec4 of inputs; each result: four uvec4 of raw bits (floats as
// floatBitsToUint, so that a NaN, an Inf or a flushed value reads back as it is).
using Inputs = std::array<glm::vec4, 8>;
using Outputs = std::array<glm::uvec4, 4>;

// The harness: one function per dispatch, chosen by u_function. Light, material and surface
// records are filled from the inputs exactly as the renderer's tables would hold them.
constexpr const char* kHarness = R"(
#include "common/bindings.glsl"
#include "common/scene_data.glsl"
#include "common/shading.glsl"
#include "common/gbuffer.glsl"

layout(local_size_x = 64) in;
layout(std430, binding = 0) readonly buffer ParityInputs { vec4 u_inputs[]; };
layout(std430, binding = 1) writeonly buffer ParityOutputs { uvec4 u_outputs[]; };
uniform uint u_function;
uniform uint u_count;

GpuLight lightFrom(vec4 position_range, vec4 direction_cutoff, vec4 intensity_exponent,
                   vec4 attenuation_inner) {
    GpuLight light;
    light.position_range = position_range;
    light.direction_one_minus_cos_cutoff = direction_cutoff;
    light.intensity_exponent = intensity_exponent;
    light.attenuation_one_minus_cos_inner = attenuation_inner;
    light.extras = vec4(-1.0, 0.0, 0.0, 0.0);
    return light;
}

GpuMaterial materialFrom(vec4 specular_k_ambient, vec4 k_d_k_s_shininess_model, float toon_bands) {
    GpuMaterial m;
    m.specular_color_k_ambient = specular_k_ambient;
    m.k_diffuse_specular_shininess_model = k_d_k_s_shininess_model;
    m.emission_toon_bands = vec4(0.0, 0.0, 0.0, toon_bands);
    m.color_opacity = vec4(1.0);
    m.metallic_roughness = vec4(0.0, 1.0, 0.0, 0.0);
    return m;
}

Surface surfaceFrom(vec3 position, vec3 normal, vec3 to_eye, vec3 diffuse_color) {
    Surface s;
    s.position = position;
    s.normal = normal;
    s.to_eye = to_eye;
    s.diffuse_color = diffuse_color;
    s.emission = vec3(0.0);
    s.material = 0u;
    s.metallic_roughness = vec2(0.0, 1.0);
    return s;
}

LightingTerms noTerms() {
    LightingTerms t;
    t.ambient = vec3(0.0);
    t.diffuse = vec3(0.0);
    t.specular = vec3(0.0);
    t.emission = vec3(0.0);
    return t;
}

void main() {
    uint i = gl_GlobalInvocationID.x;
    if (i >= u_count) return;
    vec4 a[8];
    for (uint k = 0u; k < 8u; ++k) a[k] = u_inputs[8u * i + k];
    vec4 r0 = vec4(0.0), r1 = vec4(0.0);
    uvec4 q0 = uvec4(0u);
    bool integer = false;
    if (u_function == PARITY_CONSTANTS) {
        r0.x = kParityConstants[min(i, uint(kParityConstants.length() - 1))];
    } else if (u_function == PARITY_SATURATED_PRODUCT) {
        r0.xyz = saturatedProduct(a[0].xyz, a[1].xyz);
    } else if (u_function == PARITY_ONE_MINUS_COS_BETWEEN) {
        r0.x = oneMinusCosBetween(a[0].xyz, a[1].xyz);
    } else if (u_function == PARITY_LOG_OF_ONE_MINUS) {
        r0.x = logOfOneMinus(a[0].x);
    } else if (u_function == PARITY_POW_OF_ONE_MINUS) {
        r0.x = powOfOneMinus(a[0].x, a[0].y);
    } else if (u_function == PARITY_DISTANCE_FALLOFF) {
        r0.x = distanceFalloff(a[0].xyz, a[0].w);
    } else if (u_function == PARITY_RANGE_WINDOW) {
        r0.x = rangeWindow(a[0].x, a[0].y);
    } else if (u_function == PARITY_SPOT_CONE) {
        r0.x = spotCone(lightFrom(vec4(0.0), a[0], a[1], a[2]), a[3].xyz);
    } else if (u_function == PARITY_LIGHT_ON_THE_POINT) {
        r0.x = lightOnThePoint(a[0].x, a[1].xyz) ? 1.0 : 0.0;
    } else if (u_function == PARITY_TRAVEL_DIRECTION) {
        r0.xyz = travelDirection(a[0].xyz, a[0].w, a[1].xyz);
    } else if (u_function == PARITY_ADD_DIRECT_LIGHT) {
        LightingTerms terms = noTerms();
        addDirectLight(a[0].xyz, a[1].xyz, a[0].w, surfaceFrom(vec3(0.0), a[2].xyz, a[3].xyz, a[4].xyz),
                       materialFrom(a[5], a[6], a[7].x), terms);
        r0.xyz = terms.diffuse;
        r1.xyz = terms.specular;
    } else if (u_function == PARITY_ADD_LOCAL_LIGHT) {
        LightingTerms terms = noTerms();
        // Material: k_d 0.6, k_s a[7].w, shininess a[6].w, white C_spec, Phong.
        addLocalLight(lightFrom(a[0], a[1], a[2], a[3]), a[4].w == 1.0 ? GBR_LIGHT_SPOT : GBR_LIGHT_POINT,
                       surfaceFrom(a[4].xyz, a[5].xyz, a[6].xyz, a[7].xyz),
                       materialFrom(vec4(1.0, 1.0, 1.0, 0.1), vec4(0.6, a[7].w, a[6].w, 0.0), 4.0), terms);
        r0.xyz = terms.diffuse;
        r1.xyz = terms.specular;
    } else if (u_function == PARITY_FINITE_RADIANCE) {
        r0.xyz = finiteRadiance(a[0].xyz);
    } else if (u_function == PARITY_WITH_METALLIC_ROUGHNESS) {
        GpuMaterial m = withMetallicRoughness(materialFrom(vec4(1.0, 1.0, 1.0, a[1].z), vec4(0.0), 4.0),
                                              a[0].rgb, a[1].xy);
        r0.xyz = m.specular_color_k_ambient.rgb;
        r1.xyz = m.k_diffuse_specular_shininess_model.xyz;
    } else if (u_function == PARITY_ENVIRONMENT_TERM) {
        Surface s = surfaceFrom(vec3(0.0), vec3(0.0, 1.0, 0.0), vec3(0.0, 1.0, 0.0), a[0].rgb);
        s.metallic_roughness = a[1].xy;
        r0.xyz = environmentTerm(s, a[1].z);
    } else if (u_function == PARITY_OCT_DECODE) {
        r0.xyz = octDecode(uvec2(a[0].xy));
    } else if (u_function == PARITY_OCT_ENCODE) {
        q0.xy = octEncode(a[0].xyz);
        integer = true;
    } else if (u_function == PARITY_ENCODE_COLOR) {
        q0.xyz = encodeColor(a[0].rgb, a[0].w);
        integer = true;
    } else if (u_function == PARITY_DECODE_COLOR) {
        r0.xyz = decodeColor(uvec3(a[0].rgb), a[0].w);
    } else if (u_function == PARITY_ENCODE_UNORM) {
        q0.x = encodeUnorm(a[0].x, a[0].y);
        integer = true;
    }
    u_outputs[2u * i] = integer ? q0 : floatBitsToUint(r0);
    u_outputs[2u * i + 1u] = floatBitsToUint(r1);
}
)";

// The harness text with the array the CONSTANTS table reads back: every shared constant by its
// GLSL name, in the table's order (the function ids come as defines, harnessDefines()).
std::string harnessSource() {
    std::string text = "const float kParityConstants[] = float[](";
    bool first = true;
    for (const SharedShadingConstant& c : kSharedShadingConstants) {
        text += (first ? "" : ", ") + std::string(c.glsl_name);
        first = false;
    }
    text += ");\n";
    // kParityConstants needs the constants, so it goes after the includes.
    std::string harness = kHarness;
    const auto at = harness.find("layout(local_size_x");
    return harness.substr(0, at) + text + harness.substr(at);
}

std::vector<std::string> harnessDefines() {
    ShaderFeatures features;
    features.specular = true;  // addDirectLight's highlight
    features.toon = true;      // and its bands
    features.gbuffer = GBufferLayoutKind::Compact;  // gbuffer.glsl's encodings
    std::vector<std::string> defines = features.preludeDefines();
    unsigned id = 0;
#define GBR_PARITY_DEFINE(name) defines.push_back("PARITY_" #name " " + std::to_string(id++) + "u");
    GBR_PARITY_FUNCTIONS(GBR_PARITY_DEFINE)
#undef GBR_PARITY_DEFINE
    return defines;
}

const gl::Program& harnessProgram() {
    static std::optional<gl::Program> program;
    if (!program) {
        sharedRenderer();  // makes the context
        auto source = gl::assembleShaderText("shading_parity.comp", harnessSource(), harnessDefines());
        if (!source) {
            ADD_FAILURE() << source.error().message;
            std::abort();
        }
        auto built = gl::Program::buildCompute("shading parity", {GL_COMPUTE_SHADER, "shading_parity.comp", *source});
        if (!built) {
            ADD_FAILURE() << built.error().message;
            std::abort();
        }
        program = std::move(*built);
    }
    return *program;
}

std::vector<Outputs> runOnGl(Fn fn, const std::vector<Inputs>& cases) {
    const gl::Program& program = harnessProgram();
    FrameUniforms frame{};
    frame.params = glm::vec4(kCutoff, 0.0f, 0.0f, 0.0f);
    frame.eye = glm::vec4(kEye, 0.0f);
    const gl::Buffer uniforms = gl::Buffer::create("parity frame", sizeof frame, &frame);
    const gl::Buffer inputs = gl::Buffer::create("parity inputs", cases.size() * sizeof(Inputs), cases.data());
    std::vector<Outputs> results(cases.size());
    const gl::Buffer outputs = gl::Buffer::create("parity outputs", results.size() * 2 * sizeof(glm::uvec4), nullptr);
    uniforms.bindBase(GL_UNIFORM_BUFFER, binding::kFrame);
    inputs.bindBase(GL_SHADER_STORAGE_BUFFER, 0);
    outputs.bindBase(GL_SHADER_STORAGE_BUFFER, 1);
    program.set("u_function", unsigned(fn));
    program.set("u_count", unsigned(cases.size()));
    program.dispatch(unsigned(cases.size() + 63) / 64, 1, 1, GL_BUFFER_UPDATE_BARRIER_BIT);
    std::vector<glm::uvec4> raw(results.size() * 2);
    glGetNamedBufferSubData(outputs.id(), 0, GLsizeiptr(raw.size() * sizeof(glm::uvec4)), raw.data());
    for (std::size_t i = 0; i < results.size(); ++i) results[i] = {raw[2 * i], raw[2 * i + 1], {}, {}};
    return results;
}

// ------------------------------------------------------------------------------ judging

float asFloat(std::uint32_t bits) { return std::bit_cast<float>(bits); }
glm::dvec3 floats3(const glm::uvec4& o) { return {asFloat(o.x), asFloat(o.y), asFloat(o.z)}; }
glm::dvec3 d3(const glm::vec4& v) { return glm::dvec3(glm::vec3(v)); }

// One case's verdict: the largest |gl - ref| / tolerance over its outputs (> 1 fails, +inf for
// a decision that differs), or `boundary` where an input lies within rounding of a threshold.
struct Verdict {
    double excess = 0.0;
    bool boundary = false;
    void add(double e) { excess = std::max(excess, e); }
};

// |gl - ref| / (rel |ref| + FLT_MIN), with equal values (infinities included) at 0 and NaN at +inf.
double excessOf(double gl, double ref, double rel, double abs_extra = 0.0) {
    if (gl == ref) return 0.0;
    if (std::isnan(gl) || std::isnan(ref)) return kInf;
    return std::abs(gl - ref) / (rel * std::abs(ref) + abs_extra + kFloatMin);
}
// A value the GLSL holds as float: the double result saturated at the largest float, as every
// product of the GLSL is (the double reference saturates at the largest double).
double asGlValue(double ref) { return std::min(ref, kMaxFloat); }
// A case whose inputs lie within rounding of a decision's threshold, where float and double
// may decide differently: it is on the boundary, and not judged, only when they do disagree.
Verdict onBoundaryIf(bool near_threshold, Verdict v) {
    if (near_threshold && !(v.excess <= 1.0)) return Verdict{0.0, true};
    return v;
}
// Exact agreement of a decision.
double sameDecision(bool gl, bool ref) { return gl == ref ? 0.0 : kInf; }

struct ParityTable {
    std::vector<Inputs> cases;
    std::function<Verdict(const Inputs&, const Outputs&)> judge;
    std::function<Inputs(Inputs)> perturb;  // inputs whose reference the GL result must miss
};

void expectParity(Fn fn, const char* name, const ParityTable& t) {
    ASSERT_FALSE(t.cases.empty());
    const std::vector<Outputs> gl = runOnGl(fn, t.cases);
    double worst = 0.0, perturbed_worst = 0.0;
    std::size_t worst_case = 0, boundary = 0, failing = 0;
    std::string failing_cases;
    std::set<std::array<std::uint32_t, 8>> distinct;
    for (std::size_t i = 0; i < t.cases.size(); ++i) {
        const Verdict v = t.judge(t.cases[i], gl[i]);
        if (v.boundary) ++boundary;
        if (!v.boundary && !(v.excess <= 1.0) && ++failing <= 8) failing_cases += " " + std::to_string(i);
        if (!v.boundary && !(v.excess <= worst)) {
            worst = v.excess;
            worst_case = i;
        }
        const Verdict p = t.judge(t.perturb(t.cases[i]), gl[i]);
        if (!p.boundary) perturbed_worst = std::max(perturbed_worst, p.excess);
        distinct.insert({gl[i][0].x, gl[i][0].y, gl[i][0].z, gl[i][0].w, gl[i][1].x, gl[i][1].y, gl[i][1].z,
                         gl[i][1].w});
    }
    std::printf("[parity] %s: %zu cases (%zu on a decision boundary), %zu distinct results, worst "
                "error / tolerance %.3g; against perturbed inputs %.3g\n",
                name, t.cases.size(), boundary, distinct.size(), worst, perturbed_worst);
    const Inputs& in = t.cases[worst_case];
    EXPECT_LE(worst, 1.0) << name << ": " << failing << " cases fail (" << failing_cases << " ...); the worst, case " << worst_case << ", inputs (" << in[0].x << ", " << in[0].y
                          << ", " << in[0].z << ", " << in[0].w << "), (" << in[1].x << ", " << in[1].y << ", "
                          << in[1].z << ", " << in[1].w << ") ...; GL "
                          << asFloat(gl[worst_case][0].x) << " " << asFloat(gl[worst_case][0].y) << " "
                          << asFloat(gl[worst_case][0].z) << " / " << asFloat(gl[worst_case][1].x) << " "
                          << asFloat(gl[worst_case][1].y) << " " << asFloat(gl[worst_case][1].z);
    EXPECT_LE(boundary * 10, t.cases.size()) << name << ": too many cases on a decision boundary to check";
    EXPECT_GE(distinct.size(), 2u) << name << ": results do not vary";
    EXPECT_GT(perturbed_worst, 1.0) << name << ": perturbed inputs still pass, the tolerance checks nothing";
}

// ------------------------------------------------------------------------------ inputs

Inputs in(glm::vec4 a, glm::vec4 b = {}, glm::vec4 c = {}, glm::vec4 d = {}, glm::vec4 e = {},
          glm::vec4 f = {}, glm::vec4 g = {}, glm::vec4 h = {}) {
    return {a, b, c, d, e, f, g, h};
}

// Unit vectors in every direction, the axes first (exact), then random ones.
std::vector<glm::dvec3> unitVectors(std::size_t random_count, unsigned seed) {
    std::vector<glm::dvec3> out = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    std::mt19937 rng(seed);
    std::normal_distribution<double> g;
    while (out.size() < 6 + random_count) {
        const glm::dvec3 v(g(rng), g(rng), g(rng));
        if (glm::length(v) > 1e-3) out.push_back(glm::normalize(v));
    }
    return out;
}

// A unit vector at `angle` radians from unit `axis`, turned about it by `turn`.
glm::dvec3 atAngle(const glm::dvec3& axis, double angle, double turn) {
    const glm::dvec3 helper = std::abs(axis.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
    const glm::dvec3 u = glm::normalize(glm::cross(axis, helper));
    const glm::dvec3 w = glm::cross(axis, u);
    return glm::normalize(axis * std::cos(angle) + (u * std::cos(turn) + w * std::sin(turn)) * std::sin(angle));
}

glm::vec4 v4(const glm::dvec3& v, double w = 0.0) { return {glm::vec3(v), float(w)}; }

// ------------------------------------------------------------------------------ tables

// The generated constants read back as exactly the float nearest to the C++ value.
TEST(ShadingParity, SharedConstantsReachTheGlslAsTheNearestFloat) {
    ParityTable t;
    for (const SharedShadingConstant& c : kSharedShadingConstants) t.cases.push_back(in({float(c.value), 0, 0, 0}));
    t.judge = [](const Inputs& i, const Outputs& o) {
        return Verdict{std::bit_cast<std::uint32_t>(i[0].x) == o[0].x ? 0.0 : kInf};
    };
    t.perturb = [](Inputs i) {
        i[0].x = std::nextafter(i[0].x, kFloatInf);
        return i;
    };
    // The table's order is the GLSL array's: case k reads constant k.
    expectParity(Fn::CONSTANTS, "generated constants", t);
}

// saturatedProduct: exact. One correctly rounded float product of the same float inputs (the
// double product of two floats is exact), saturated at FLT_MAX instead of overflowing.
TEST(ShadingParity, SaturatedProductIsTheRoundedProductSaturatedAtTheLargestFloat) {
    ParityTable t;
    const float intensities[] = {1.0f, 0.5f, 3.7e5f, 1e38f, FLT_MAX, 1e-30f, 0.0f};
    const float factors[] = {1.0f, 1e8f, 0.0f, 1e-8f, 2.5f, 1e30f, 0.3f};
    for (float a : intensities)
        for (float b : factors) t.cases.push_back(in({a, b, 0.7f * a, 0}, {b, 1.5f * b, 2.0f, 0}));
    t.judge = [](const Inputs& i, const Outputs& o) {
        const glm::dvec3 ref = reference::saturatedProduct(d3(i[0]), d3(i[1]));
        const glm::dvec3 gl = floats3(o[0]);
        Verdict v;
        for (int c = 0; c < 3; ++c) {
            const double expected = double(float(asGlValue(ref[c])));
            v.add(std::abs(expected) < kFloatMin ? (std::abs(gl[c]) <= kFloatMin ? 0.0 : kInf)
                                                 : (gl[c] == expected ? 0.0 : kInf));
        }
        return v;
    };
    t.perturb = [](Inputs i) {
        i[1] *= 1.0f + 1e-6f;
        return i;
    };
    expectParity(Fn::SATURATED_PRODUCT, "saturatedProduct", t);
}

// oneMinusCosBetween: relative 8 u. Three rounded differences squared and summed, every term
// >= 0, so nothing cancels: five or six roundings.
TEST(ShadingParity, OneMinusCosBetweenKeepsTinyAngles) {
    ParityTable t;
    const double angles[] = {0.0, 1e-7, 1e-5, 1.745e-5, 1e-3, 0.1, 1.0, std::numbers::pi / 2, 2.0, std::numbers::pi};
    for (const glm::dvec3& axis : unitVectors(6, 1))
        for (double angle : angles) t.cases.push_back(in(v4(atAngle(axis, angle, 0.7)), v4(axis)));
    t.cases.push_back(in({0, 0, 0, 0}, {0, 1, 0, 0}));  // a zero vector: 1/2, no NaN
    t.judge = [](const Inputs& i, const Outputs& o) {
        return Verdict{excessOf(asFloat(o[0].x), reference::oneMinusCosBetween(d3(i[0]), d3(i[1])), 8 * kU)};
    };
    t.perturb = [](Inputs i) {
        i[0] *= 1.0f + 1e-5f;
        return i;
    };
    expectParity(Fn::ONE_MINUS_COS_BETWEEN, "oneMinusCosBetween", t);
}

// logOfOneMinus against std::log1p(-v): relative 8 u. The series is exact to 5e-11; the
// argument reduction and the series' Horner steps are a few roundings, and the two parts of
// k ln 2 + series never cancel (|series| <= 0.35 < ln 2).
TEST(ShadingParity, LogOfOneMinusIsLog1pToAFewUlps) {
    ParityTable t;
    std::vector<double> vs = {0.0, 1e-30, 1e-20, 1e-10, 1e-7, 1e-4, 0.01, 0.1, 0.29289321, 0.29289323,
                              0.3, 0.5, 0.70710678, 0.9, 0.99, 0.999999, 1.0 - 0x1.0p-24};
    std::mt19937 rng(2);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    for (int k = 0; k < 100; ++k) vs.push_back(unit(rng));
    for (int k = 0; k < 20; ++k) vs.push_back(std::pow(10.0, -12.0 * unit(rng)));
    for (double v : vs) t.cases.push_back(in({float(v), 0, 0, 0}));
    t.judge = [](const Inputs& i, const Outputs& o) {
        return Verdict{excessOf(asFloat(o[0].x), reference::logOfOneMinus(i[0].x), 8 * kU)};
    };
    t.perturb = [](Inputs i) {
        i[0].x *= 1.0f + 1e-5f;
        return i;
    };
    expectParity(Fn::LOG_OF_ONE_MINUS, "logOfOneMinus", t);
}

// The tolerance of (1 - v)^e = exp(y), y = e log1p(-v): exp passes y's absolute error on as a
// relative one, and y is off by |y| times (a few u of the log, one of the product); exp adds
// its own few u. Relative 16 u (1 + |y|).
double powTolerance(double v, double e) {
    const double y = v >= 1.0 || e == 0.0 ? 0.0 : e * std::log1p(-v);
    return 16 * kU * (1.0 + std::abs(y));
}

// powOfOneMinus: relative 16 u (1 + |e log1p(-v)|); exactly 1 for e = 0, exactly 0 for v >= 1.
TEST(ShadingParity, PowOfOneMinusKeepsHighExponentsPrecise) {
    ParityTable t;
    const double vs[] = {0.0, 1e-10, 1.5e-10, 1e-6, 1e-4, 0.01, 0.3, 0.5, 0.9, 0.999, 1.0};
    const double es[] = {0.0, 1.0, 2.5, 12.0, 100.0, 1e4, 1e30, FLT_MAX, 2.3e38, 2.4e38};
    for (double v : vs)
        for (double e : es) t.cases.push_back(in({float(v), float(e), 0, 0}));
    t.judge = [](const Inputs& i, const Outputs& o) {
        const double v = i[0].x, e = i[0].y;
        const double gl = asFloat(o[0].x), ref = reference::powOfOneMinus(v, e);
        if (e == 0.0 || v == 0.0 || v >= 1.0) return Verdict{gl == ref ? 0.0 : kInf};  // x^0 = 1^e = 1, 0^e = 0
        return Verdict{excessOf(gl, ref, powTolerance(v, e))};
    };
    t.perturb = [](Inputs i) {
        i[0].y = i[0].y * 1.001f + 0.001f;
        return i;
    };
    expectParity(Fn::POW_OF_ONE_MINUS, "powOfOneMinus", t);
}

// distanceFalloff: relative 16 u. a + b d + c d^2 with a, b, c >= 0 has no cancellation (five
// roundings), and GLSL's 1 / x is within 2.5 ulp. Past float range D is +inf and 1 / D = 0,
// where the double is below FLT_MIN: the absolute floor.
TEST(ShadingParity, DistanceFalloffIsOneOverTheFlooredQuadratic) {
    ParityTable t;
    const glm::vec3 abcs[] = {{1, 0, 1}, {1, 0, 0}, {0, 0, 1}, {0, 0, 0}, {0.5f, 0.2f, 0.05f},
                              {1e-10f, 0, 1e-10f}, {1e30f, 0, 0}, {0, 1, 0}};
    const float ds[] = {0.0f, 1e-7f, 0.5f, 1.0f, 3.3f, 10.0f, 1e4f, 1e19f, 1e25f};
    for (const glm::vec3& abc : abcs)
        for (float d : ds) t.cases.push_back(in({abc, d}));
    t.judge = [](const Inputs& i, const Outputs& o) {
        return Verdict{excessOf(asFloat(o[0].x), reference::distanceFalloff(d3(i[0]), i[0].w), 16 * kU)};
    };
    t.perturb = [](Inputs i) {
        i[0].w = i[0].w * 1.001f + 0.001f;
        return i;
    };
    expectParity(Fn::DISTANCE_FALLOFF, "distanceFalloff", t);
}

// rangeWindow: absolute 16 u. 1 - r^4 for r <= 1 keeps the absolute error of r^4 (a division,
// 2.5 ulp, times four, and two products). Exact: 1 without a range, 0 beyond it.
TEST(ShadingParity, RangeWindowFadesToExactlyZeroAtTheRange) {
    ParityTable t;
    const float ranges[] = {0.0f, -1.0f, 1.0f, 10.0f, 1e-6f, 1e20f};
    const float fractions[] = {0.0f, 0.1f, 0.5f, 0.9f, 0.999f, 1.0f, 1.001f, 2.0f, 1e30f};
    for (float range : ranges)
        for (float f : fractions) t.cases.push_back(in({range, range > 0.0f ? f * range : f, 0, 0}));
    t.judge = [](const Inputs& i, const Outputs& o) {
        const double range = i[0].x, d = i[0].y;
        const double gl = asFloat(o[0].x), ref = reference::rangeWindow(range, d);
        if (range <= 0.0) return Verdict{gl == 1.0 ? 0.0 : kInf};
        if (d >= 1.001 * range) return Verdict{gl == 0.0 ? 0.0 : kInf};
        return Verdict{excessOf(gl, ref, 0.0, 16 * kU)};
    };
    t.perturb = [](Inputs i) {
        i[0].y = i[0].y * 1.01f + 0.01f;
        return i;
    };
    expectParity(Fn::RANGE_WINDOW, "rangeWindow", t);
}

// spotCone. The gate 1 - cos(phi) <= 1 - cos(cutoff) agrees exactly (outside: exactly 0),
// except within 16 u (relative) of the edge. Inside: the exponent's value as powOfOneMinus,
// with 1 - cos(phi)'s own 8 u passed through the power (e 8 u p / (1 - p)); the smooth cone's t = (c - p) / max(1e-3, c - i) keeps the
// absolute error of c - p (16 u of c + p) over the ramp's width, doubled by t^2.
TEST(ShadingParity, SpotConeMatchesWithBothFalloffs) {
    ParityTable t;
    const double cutoffs[] = {0.0, 0.001, 1.0, 15.0, 30.0, 60.0, 89.9, 90.0};
    const double fractions[] = {0.0, 0.25, 0.5, 0.9, 0.999, 1.01, 1.5, 3.0};
    const glm::dvec3 axes[] = {{0, -1, 0}, glm::normalize(glm::dvec3(0.3, -1.0, 0.2)), {1, 0, 0}};
    struct Falloff {
        double exponent;
        double inner_fraction;  // of the cutoff; < 0: the exponent
    };
    const Falloff falloffs[] = {{0.0, -1}, {1.0, -1}, {7.0, -1}, {1e4, -1}, {1.0, 0.0}, {1.0, 0.5}, {1.0, 1.0}};
    for (const glm::dvec3& axis : axes)
        for (double cutoff : cutoffs)
            for (const Falloff& f : falloffs)
                for (double fraction : fractions) {
                    const double angle = glm::radians(std::min(cutoff * fraction, 179.0));
                    const double inner = f.inner_fraction < 0.0 ? kUseExponent : oneMinusCosDegrees(f.inner_fraction * cutoff);
                    t.cases.push_back(in(v4(axis, oneMinusCosDegrees(cutoff)), {1, 1, 1, float(f.exponent)},
                                         {1, 0, 0, float(inner)}, v4(atAngle(axis, angle, 1.1))));
                }
    // The hostile directions: l against the axis, l perpendicular (on a 90-degree cone's edge), l zero.
    for (double cutoff : {30.0, 90.0}) {
        t.cases.push_back(in({0, -1, 0, float(oneMinusCosDegrees(cutoff))}, {1, 1, 1, 1}, {1, 0, 0, 2}, {0, 1, 0, 0}));
        t.cases.push_back(in({0, -1, 0, float(oneMinusCosDegrees(cutoff))}, {1, 1, 1, 0}, {1, 0, 0, 2}, {1, 0, 0, 0}));
        t.cases.push_back(in({0, -1, 0, float(oneMinusCosDegrees(cutoff))}, {1, 1, 1, 1}, {1, 0, 0, 2}, {0, 0, 0, 0}));
    }
    t.judge = [](const Inputs& i, const Outputs& o) {
        reference::ShadingLight light;
        light.direction = d3(i[0]);
        light.one_minus_cos_cutoff = i[0].w;
        light.exponent = i[1].w;
        light.one_minus_cos_inner = i[2].w;
        const glm::dvec3 l = d3(i[3]);
        const double gl = asFloat(o[0].x), ref = reference::spotCone(light, l);
        const double p = reference::oneMinusCosBetween(l, light.direction), c = light.one_minus_cos_cutoff;
        Verdict v;
        if (p > c) {
            v.add(gl == 0.0 && ref == 0.0 ? 0.0 : kInf);  // outside the cone: exactly zero
        } else if (light.one_minus_cos_inner == kUseExponent) {
            // p's own 8 u passes through (1 - p)^e as e 8 u p / (1 - p).
            v.add(excessOf(gl, ref, powTolerance(p, light.exponent) +
                                        light.exponent * 8 * kU * p / std::max(1.0 - p, 1e-30)));
        } else {
            const double width = std::max(kMinSmoothConeWidth, c - light.one_minus_cos_inner);
            const double t_ref = std::sqrt(ref);
            const double dt = 16 * kU * (p + c) / width + 4 * kU * t_ref;
            v.add(std::abs(gl - ref) / (2.0 * t_ref * dt + dt * dt + kFloatMin));
        }
        return onBoundaryIf(std::abs(p - c) <= 16 * kU * (p + c), v);
    };
    t.perturb = [](Inputs i) {
        i[1].w = i[1].w * 1.01f + 0.01f;
        i[0].w *= 1.01f;
        return i;
    };
    expectParity(Fn::SPOT_CONE, "spotCone", t);
}

// lightOnThePoint: exact, except within 1e-5 (relative) of the threshold 1e-6 (1 + |p - e|),
// where the float rounding of |p - e| may decide either way.
TEST(ShadingParity, LightOnThePointDecidesAsTheReference) {
    ParityTable t;
    const glm::dvec3 points[] = {{0, 0, 0}, {1e3, 0, 0}, {0.3, -2, 1}, {1e5, 2e5, -3e5}, glm::dvec3(kEye)};
    const double fractions[] = {0.0, 0.5, 0.9, 1.0, 1.1, 2.0, 1e3};
    for (const glm::dvec3& p : points) {
        const double threshold = kOnThePoint * (1.0 + glm::length(glm::dvec3(glm::vec3(p)) - glm::dvec3(kEye)));
        for (double f : fractions) t.cases.push_back(in({float(f * threshold), 0, 0, 0}, v4(p)));
    }
    t.judge = [](const Inputs& i, const Outputs& o) {
        const double d = i[0].x;
        const glm::dvec3 p = d3(i[1]);
        const double threshold = kOnThePoint * (1.0 + glm::length(p - glm::dvec3(kEye)));
        const bool ref = reference::lightOnThePoint(d, p, glm::dvec3(kEye));
        return onBoundaryIf(std::abs(d - threshold) <= 1e-5 * threshold,
                            Verdict{sameDecision(asFloat(o[0].x) == 1.0f, ref)});
    };
    t.perturb = [](Inputs i) {
        i[0].x *= 0.8f;
        return i;
    };
    expectParity(Fn::LIGHT_ON_THE_POINT, "lightOnThePoint", t);
}

// travelDirection: 4 u of the result's largest component (one division, 2.5 ulp); d = 0 gives
// exactly -n.
TEST(ShadingParity, TravelDirectionFallsBackToTheNormalOnThePoint) {
    ParityTable t;
    for (const glm::dvec3& u : unitVectors(10, 3))
        for (double d : {1e-5, 0.5, 3.0, 1e6}) {
            const glm::vec3 from(u * d);
            t.cases.push_back(in({from, glm::length(from)}, {0, 1, 0, 0}));
        }
    for (const glm::dvec3& n : unitVectors(4, 4)) t.cases.push_back(in({0, 0, 0, 0}, v4(n)));
    t.judge = [](const Inputs& i, const Outputs& o) {
        const glm::dvec3 ref = reference::travelDirection(d3(i[0]), i[0].w, d3(i[1]));
        const glm::dvec3 gl = floats3(o[0]);
        const double scale = std::max({std::abs(ref.x), std::abs(ref.y), std::abs(ref.z)});
        Verdict v;
        for (int c = 0; c < 3; ++c) v.add(i[0].w == 0.0f ? (gl[c] == ref[c] ? 0.0 : kInf) : excessOf(gl[c], ref[c], 0.0, 4 * kU * scale));
        return v;
    };
    t.perturb = [](Inputs i) {
        i[0].w = i[0].w * 1.001f + 1e-3f;
        i[1] *= -1.0f;
        return i;
    };
    expectParity(Fn::TRAVEL_DIRECTION, "travelDirection", t);
}

// The relative tolerance of a highlight (1 - q)^e with q = 1 - cos(r, v): powOfOneMinus's, plus
// q's own error (r is within 8 u of its components, so q is within 16 u (|r - v| + q)) passed
// through the power, e dq / (1 - q).
double specularTolerance(double q, double e, double r_minus_v) {
    if (e == 0.0) return 0.0;
    const double dq = 16 * kU * (r_minus_v + q);
    return powTolerance(q, e) + e * dq / std::max(1.0 - q, 1e-30);
}

// addDirectLight, diffuse and specular, Phong and toon. The gate dot(-l, n) > 1e-6 and the
// toon decisions (f's band, s >= 0.5) agree exactly away from their thresholds (f within 8 u of
// the gate or of a band's edge, s within its own tolerance of 0.5). Values: relative 16 u for
// the product I (scale k C f) (five roundings), plus f's absolute 4 u (a dot product of unit
// vectors) for the Phong diffuse, plus specularTolerance for the highlight.
TEST(ShadingParity, AddDirectLightMatchesWithItsGatesAndToonBands) {
    ParityTable t;
    const glm::dvec3 n(0, 1, 0);
    struct Light {
        glm::dvec3 l;
        glm::dvec3 intensity;
        double scale;
    };
    std::vector<Light> lights;
    for (double angle : {0.0, 0.3, 0.8, 1.2, 1.5, std::numbers::pi / 2, 1.7, 3.0})
        for (double turn : {0.0, 2.0}) lights.push_back({-atAngle(n, angle, turn), {1.0, 0.8, 0.5}, 1.0});
    lights.push_back({{0, -1, 0}, {1e38, 1e38, 1e38}, 1e8});     // saturates
    lights.push_back({{0, -1, 0}, {FLT_MAX, 1.0, 0.0}, 1.0});     // saturates in one channel
    lights.push_back({{0, -1, 0}, {1e-30, 1e-30, 1e-30}, 1e-8});  // tiny
    lights.push_back({{1, 0, 0}, {1e38, 1, 1}, 1e8});             // in the plane: gate, exact zero
    lights.push_back({{0, 0, 0}, {1, 1, 1}, 1.0});                 // a zero direction: gate
    lights.push_back({{0, 1, 0}, {1e38, 1, 1}, 1.0});              // from behind
    struct Mat {
        double k_d, k_s, shininess;
        bool toon;
        double bands;
    };
    const Mat mats[] = {{0.6, 0.3, 12, false, 4}, {0.6, 0.3, 0, false, 4}, {0.5, 0.5, 1e4, false, 4},
                        {0.0, 1.0, 1, false, 4},  {0.6, 0.0, 12, false, 4}, {0.6, 0.3, 12, true, 4},
                        {0.6, 0.3, 40, true, 3},  {0.6, 0.3, FLT_MAX, false, 4}};
    const glm::dvec3 eyes[] = {{0, 1, 0}, glm::normalize(glm::dvec3(0.5, 1, 0.2)), glm::normalize(glm::dvec3(-1, 0.05, 0))};
    for (const Light& light : lights)
        for (const Mat& m : mats)
            for (const glm::dvec3& v : eyes)
                t.cases.push_back(in(v4(light.l, light.scale), v4(light.intensity), v4(n), v4(v), {0.9f, 0.7f, 0.2f, 0},
                                     {1.0f, 0.9f, 0.8f, 0.1f}, {float(m.k_d), float(m.k_s), float(m.shininess), m.toon ? 1.0f : 0.0f},
                                     {float(m.bands), 0, 0, 0}));
    // The exact mirror direction with shininess 0 and 1e4: 0^0 = 1 and (1 - 0)^1e4 = 1.
    t.cases.push_back(in({0, -1, 0, 1}, {1, 1, 1, 0}, v4(n), {0, 1, 0, 0}, {1, 1, 1, 0}, {1, 1, 1, 0.1f},
                         {0.6f, 0.3f, 1e4f, 0}, {4, 0, 0, 0}));
    t.judge = [](const Inputs& i, const Outputs& o) {
        reference::Surface s;
        s.normal = d3(i[2]);
        s.to_eye = d3(i[3]);
        s.diffuse_color = d3(i[4]);
        reference::ShadingMaterial m;
        m.specular_color = d3(i[5]);
        m.k_diffuse = i[6].x;
        m.k_specular = i[6].y;
        m.shininess = i[6].z;
        m.toon = i[6].w == 1.0f;
        m.toon_bands = i[7].x;
        const glm::dvec3 l = d3(i[0]), intensity = d3(i[1]);
        const double scale = i[0].w;
        reference::LightingTerms terms;
        reference::addDirectLight(l, intensity, scale, s, m, terms);
        const double f = glm::dot(-l, s.normal);
        const glm::dvec3 r = l - 2.0 * glm::dot(s.normal, l) * s.normal;
        const double q = reference::oneMinusCosBetween(r, s.to_eye);
        const double spec = reference::powOfOneMinus(q, m.shininess);
        const double spec_tolerance = specularTolerance(q, m.shininess, glm::length(r - s.to_eye));
        const bool near = std::abs(f - kMinCosIncidence) <= 8 * kU ||
                          (m.toon && std::abs(f * m.toon_bands - std::round(f * m.toon_bands)) <= 8 * kU * m.toon_bands) ||
                          (m.toon && std::abs(spec - 0.5) <= spec_tolerance * 0.5 + 8 * kU);
        Verdict v;
        const glm::dvec3 diffuse = floats3(o[0]), specular = floats3(o[1]);
        for (int c = 0; c < 3; ++c) {
            const double ref_d = asGlValue(terms.diffuse[c]), ref_s = asGlValue(terms.specular[c]);
            const double f_abs = m.toon ? 0.0 : 4 * kU * asGlValue(intensity[c] * scale * m.k_diffuse * s.diffuse_color[c]);
            v.add(excessOf(diffuse[c], ref_d, 16 * kU, f_abs));
            v.add(excessOf(specular[c], ref_s, 16 * kU + (m.toon ? 0.0 : spec_tolerance)));
        }
        return onBoundaryIf(near, v);
    };
    t.perturb = [](Inputs i) {
        i[0] = glm::vec4(glm::normalize(glm::vec3(i[0]) + glm::vec3(0.01f, 0.0f, 0.003f)), i[0].w);
        return i;
    };
    expectParity(Fn::ADD_DIRECT_LIGHT, "addDirectLight", t);
}

// addLocalLight, the whole per-light evaluation with the frame's eye and cutoff EPS: the
// functions above composed, plus the float difference p - L, whose rounding (u of |p| + |L|)
// moves l by 8 u (|p| + |L|) / d and d by as much relative. Relative 64 u plus that, times
// (2 + the highlight's exponent), for both terms. The gates (4.4's cutoff, the range, the
// cone, the incidence, the on-the-point rule) agree exactly away from their thresholds.
TEST(ShadingParity, AddLocalLightMatchesEndToEndForOneLight) {
    ParityTable t;
    struct Spot {
        double cutoff_deg, inner_deg, exponent;  // inner < 0: the exponent
    };
    const Spot spots[] = {{0.0, -1, 1}, {30, -1, 1}, {30, 20, 1}, {0.001, -1, 1e4}, {90, -1, 0}, {-1, -1, 1}};
    const glm::dvec3 point(0.3, 0.0, -0.2), n(0, 1, 0);
    const glm::dvec3 to_eye = glm::normalize(glm::dvec3(kEye) - glm::dvec3(glm::vec3(point)));
    struct Placement {
        glm::dvec3 position;
        glm::dvec3 attenuation;
        double range;
        glm::dvec3 intensity;
    };
    const Placement placements[] = {
        {{0.3, 2.0, -0.2}, {1, 0, 1}, 0.0, {1, 1, 1}},            // straight above
        {{1.5, 1.0, 0.4}, {1, 0, 1}, 0.0, {2, 1, 0.5}},           // oblique
        {{1.5, 1.0, 0.4}, {1, 0.5, 0.2}, 2.5, {2, 1, 0.5}},       // inside its range
        {{1.5, 1.0, 0.4}, {1, 0.5, 0.2}, 1.0, {2, 1, 0.5}},       // the point beyond the range: zero
        {{0.3, 3.0, -0.2}, {1, 0, 1}, 0.0, {1e-3, 1e-3, 1e-3}},   // below the cutoff EPS: zero
        {{0.3, 1.0, -0.2}, {1e-9, 0, 1e-9}, 0.0, {1e38, 1e38, 1e38}},  // D floored at 1e-8: saturates
        {{0.3, 0.0, -0.2}, {0, 0, 1}, 0.0, {1e-6, 1e-6, 1e-6}},   // on the point: l = -n, D = 1e-8
        {{0.3, 1e-7, -0.2}, {1, 0, 1}, 0.0, {1, 1, 1}},           // within 1e-6 (1 + |p - e|): on it too
        {{0.3, 0.0, 0.8}, {1, 0, 1}, 0.0, {5, 5, 5}},             // in the surface's plane: gate
        {{0.3, -1.0, -0.2}, {1, 0, 1}, 0.0, {5, 5, 5}},           // behind the surface
    };
    for (const Placement& pl : placements)
        for (const Spot& spot : spots)
            for (double shininess : {12.0, 0.0, 1e4}) {
                const bool is_spot = spot.cutoff_deg >= 0.0;
                const glm::dvec3 axis = glm::length(glm::dvec3(glm::vec3(point)) - pl.position) > 1e-3
                                            ? glm::normalize(glm::dvec3(glm::vec3(point)) - pl.position)
                                            : glm::dvec3(0, -1, 0);
                t.cases.push_back(in(v4(pl.position, pl.range), v4(axis, is_spot ? oneMinusCosDegrees(spot.cutoff_deg) : 1.0),
                                     v4(pl.intensity, spot.exponent), v4(pl.attenuation, spot.inner_deg < 0.0 ? kUseExponent : oneMinusCosDegrees(spot.inner_deg)),
                                     v4(point, is_spot ? 1.0 : 0.0), v4(n), v4(to_eye, shininess), {0.9f, 0.7f, 0.2f, 0.3f}));
            }
    t.judge = [](const Inputs& i, const Outputs& o) {
        reference::ShadingLight light;
        light.position = d3(i[0]);
        light.range = i[0].w;
        light.direction = d3(i[1]);
        light.one_minus_cos_cutoff = i[1].w;
        light.intensity = d3(i[2]);
        light.exponent = i[2].w;
        light.attenuation = d3(i[3]);
        light.one_minus_cos_inner = i[3].w;
        const bool spot = i[4].w == 1.0f;
        reference::Surface s;
        s.position = d3(i[4]);
        s.normal = d3(i[5]);
        s.to_eye = d3(i[6]);
        s.diffuse_color = d3(i[7]);
        reference::ShadingMaterial m;
        m.specular_color = glm::dvec3(1.0);
        m.k_diffuse = double(0.6f);
        m.k_specular = i[7].w;
        m.shininess = i[6].w;
        reference::ShadingScene scene;
        scene.eye = glm::dvec3(kEye);
        scene.cutoff = kCutoff;
        reference::LightingTerms terms;
        reference::addLocalLight(light, spot ? LightType::Spot : LightType::Point, s, m, scene, reference::kNoShadows, terms);
        // Where each gate stands, to tell a case on a threshold.
        const glm::dvec3 from_light = s.position - light.position;
        double d = glm::length(from_light);
        const double on_threshold = kOnThePoint * (1.0 + glm::length(s.position - scene.eye));
        const double position_error = 8 * kU * (glm::length(s.position) + glm::length(light.position));
        const bool on_point = d <= on_threshold;
        if (on_point) d = 0.0;
        const double relative_move = d > 0.0 ? position_error / d : 0.0;
        const double peak = std::max({light.intensity.r, light.intensity.g, light.intensity.b});
        const double cutoff_ratio = reference::distanceFalloff(light.attenuation, d) * peak / scene.cutoff;
        const glm::dvec3 l = reference::travelDirection(from_light, d, s.normal);
        const double f = glm::dot(-l, s.normal);
        const double p = reference::oneMinusCosBetween(l, light.direction), c = light.one_minus_cos_cutoff;
        const bool near = std::abs(d - on_threshold) <= 1e-5 * on_threshold + position_error ||
                          std::abs(cutoff_ratio - 1.0) <= 1e-5 + 4 * relative_move ||
                          (light.range > 0.0 && std::abs(d / light.range - 1.0) <= 1e-5 + relative_move) ||
                          std::abs(f - kMinCosIncidence) <= 8 * kU + 2 * relative_move ||
                          (spot && std::abs(p - c) <= 16 * kU * (p + c) + 4 * relative_move * std::sqrt(std::max(p, 0.0)));
        Verdict v;
        const double rel = (64 * kU + 4 * relative_move) * (2.0 + m.shininess + (spot ? light.exponent : 0.0));
        const glm::dvec3 diffuse = floats3(o[0]), specular = floats3(o[1]);
        for (int ch = 0; ch < 3; ++ch) {
            const double ref_d = asGlValue(terms.diffuse[ch]), ref_s = asGlValue(terms.specular[ch]);
            v.add(sameDecision(diffuse[ch] == 0.0, ref_d == 0.0));
            v.add(excessOf(diffuse[ch], ref_d, rel, 4 * kU * ref_d / std::max(f, 1e-30)));
            v.add(excessOf(specular[ch], ref_s, rel + 16 * kU * m.shininess));
        }
        return onBoundaryIf(near, v);
    };
    t.perturb = [](Inputs i) {
        i[0] += glm::vec4(0.02f, 0.03f, -0.01f, 0.0f);
        i[2] *= 1.01f;
        return i;
    };
    expectParity(Fn::ADD_LOCAL_LIGHT, "addLocalLight", t);
}

// finiteRadiance: exact. NaN becomes 0, +Inf and values past FLT_MAX become FLT_MAX.
TEST(ShadingParity, FiniteRadianceMapsNanToZeroAndInfToTheLargestFloat) {
    ParityTable t;
    const float values[] = {0.0f, 1.0f, 0.25f, 1e38f, FLT_MAX, kFloatInf, kNaN, 3e-20f, 7.5f};
    for (float a : values)
        for (float b : {1.0f, kNaN, kFloatInf}) t.cases.push_back(in({a, b, 0.5f * a, 0}));
    t.judge = [](const Inputs& i, const Outputs& o) {
        const glm::dvec3 ref = reference::finiteRadiance(d3(i[0]));
        const glm::dvec3 gl = floats3(o[0]);
        Verdict v;
        for (int c = 0; c < 3; ++c) v.add(gl[c] == double(float(ref[c])) ? 0.0 : kInf);
        return v;
    };
    t.perturb = [](Inputs i) {
        i[0] = i[0] * 2.0f + 1.0f;
        return i;
    };
    expectParity(Fn::FINITE_RADIANCE, "finiteRadiance", t);
}

// withMetallicRoughness against phongFromMetallicRoughness (k_ambient 0.1 on both sides, the
// glTF materials' value): relative and absolute 16 u. Every output is a few roundings of
// values in [0, 1] (alpha^2 = r^4, 2 / alpha^2, the cap), and k_d = (1 - m)(1 - k_a - k_s)
// subtracts values below 1, so its error is absolute.
TEST(ShadingParity, WithMetallicRoughnessMatchesTheCppRule) {
    ParityTable t;
    const glm::vec3 bases[] = {{1, 1, 1}, {0.9f, 0.5f, 0.1f}, {0, 0, 0}, {2, -1, 0.5f}, {0.04f, 0.04f, 0.04f}};
    for (const glm::vec3& base : bases)
        for (float metallic : {0.0f, 0.3f, 1.0f, 1.5f})
            for (float roughness : {0.0f, 0.01f, 0.2f, 0.5f, 0.9f, 1.0f})
                t.cases.push_back(in({base, 0}, {metallic, roughness, 0.1f, 0}));
    t.judge = [](const Inputs& i, const Outputs& o) {
        const PhongTerms ref = phongFromMetallicRoughness(d3(i[0]), i[1].x, i[1].y);
        const glm::dvec3 color = floats3(o[0]), terms = floats3(o[1]);
        Verdict v;
        for (int c = 0; c < 3; ++c) v.add(excessOf(color[c], ref.specular_color[c], 16 * kU, 16 * kU));
        v.add(excessOf(terms.x, ref.k_diffuse, 16 * kU, 16 * kU));
        v.add(excessOf(terms.y, ref.k_specular, 16 * kU, 16 * kU));
        v.add(excessOf(terms.z, ref.shininess, 16 * kU, 16 * kU));
        return v;
    };
    t.perturb = [](Inputs i) {
        i[1].y = i[1].y * 1.01f + 0.01f;
        i[1].x = i[1].x * 0.99f + 0.01f;
        return i;
    };
    expectParity(Fn::WITH_METALLIC_ROUGHNESS, "withMetallicRoughness", t);
}

// environmentTerm (the default rig's environment reflected by a metal, m I_env C_dif) against
// reference::environmentTerm: 4 u relative (two products, one clamp), exactly 0 for m <= 0 and
// I_env = 0, FLT_MAX where the product passes it.
TEST(ShadingParity, EnvironmentTermMatchesTheReference) {
    ParityTable t;
    const glm::vec3 bases[] = {{1, 1, 1}, {0.9f, 0.5f, 0.1f}, {0, 0, 0}, {0.04f, 0.3f, 0.7f}};
    for (const glm::vec3& base : bases)
        for (float metallic : {0.0f, 0.3f, 1.0f, 1.5f, -0.5f})
            for (float environment : {0.0f, 0.5f, 1.0f, 1e38f, FLT_MAX})
                t.cases.push_back(in({base, 0}, {metallic, 1.0f, environment, 0}));
    t.judge = [](const Inputs& i, const Outputs& o) {
        reference::Surface s;
        s.diffuse_color = d3(i[0]);
        s.metallic_roughness = {i[1].x, i[1].y};
        const glm::dvec3 ref = reference::environmentTerm(s, i[1].z);
        const glm::dvec3 gl = floats3(o[0]);
        Verdict v;
        for (int c = 0; c < 3; ++c) {
            const double want = asGlValue(ref[c]);
            v.add(want == 0.0 ? (gl[c] == 0.0 ? 0.0 : kInf) : excessOf(gl[c], want, 4 * kU, 0.0));
        }
        return v;
    };
    t.perturb = [](Inputs i) {
        i[1].x = i[1].x * 1.01f + 0.01f;
        return i;
    };
    expectParity(Fn::ENVIRONMENT_TERM, "environmentTerm", t);
}

// The compact G-buffer's octahedral decode in double, from gbuffer.glsl's formula: the engine
// has no C++ decoder, so this is its twin.
glm::dvec3 octDecodeDouble(glm::dvec2 q) {
    const glm::dvec2 p = q / kOctahedralScale - 1.0;
    glm::dvec3 n(p, 1.0 - std::abs(p.x) - std::abs(p.y));
    const double t = std::max(-n.z, 0.0);
    n.x += n.x >= 0.0 ? -t : t;
    n.y += n.y >= 0.0 ? -t : t;
    return glm::normalize(n);
}

// octDecode: absolute 16 u per component (q / 32767 rounds once, normalize's inversesqrt is
// within 2 ulp).
TEST(ShadingParity, OctDecodeMatchesItsDoubleFormula) {
    ParityTable t;
    const float corners[] = {0.0f, 1.0f, 16383.0f, 32766.0f, 32767.0f, 32768.0f, 65533.0f, 65534.0f};
    for (float x : corners)
        for (float y : corners) t.cases.push_back(in({x, y, 0, 0}));
    std::mt19937 rng(5);
    std::uniform_int_distribution<int> code(0, 65534);
    for (int k = 0; k < 100; ++k) t.cases.push_back(in({float(code(rng)), float(code(rng)), 0, 0}));
    t.judge = [](const Inputs& i, const Outputs& o) {
        const glm::dvec3 ref = octDecodeDouble({i[0].x, i[0].y}), gl = floats3(o[0]);
        Verdict v;
        for (int c = 0; c < 3; ++c) v.add(excessOf(gl[c], ref[c], 0.0, 16 * kU));
        return v;
    };
    t.perturb = [](Inputs i) {
        i[0].x += 1.0f;
        return i;
    };
    expectParity(Fn::OCT_DECODE, "octDecode", t);
}

// octEncode ("precise": the best of the integer points around the projection): the code's
// decoded normal must be as close to n as the best of the four points around the exact
// projection, to within 32 u (the float decode's error, twice: it judges the candidates).
TEST(ShadingParity, OctEncodeChoosesTheNearestCode) {
    ParityTable t;
    std::vector<glm::dvec3> normals = unitVectors(150, 6);
    normals.push_back(glm::normalize(glm::dvec3(1, 1, 1)));
    normals.push_back(glm::normalize(glm::dvec3(-1, 1e-6, -1e-7)));
    normals.push_back(glm::normalize(glm::dvec3(1e-7, 0, -1)));
    for (const glm::dvec3& n : normals) t.cases.push_back(in(v4(n)));
    t.judge = [](const Inputs& i, const Outputs& o) {
        const glm::dvec3 n = d3(i[0]);
        glm::dvec2 p = glm::dvec2(n) / (std::abs(n.x) + std::abs(n.y) + std::abs(n.z));
        if (n.z < 0.0) p = (1.0 - glm::abs(glm::dvec2(p.y, p.x))) * glm::dvec2(p.x >= 0.0 ? 1.0 : -1.0, p.y >= 0.0 ? 1.0 : -1.0);
        const glm::dvec2 f = glm::clamp(p + 1.0, 0.0, 2.0) * kOctahedralScale;
        double best = kInf;
        for (int k = 0; k < 4; ++k) {
            const glm::dvec2 q = glm::min(glm::dvec2((k & 1) ? std::ceil(f.x) : std::floor(f.x), (k & 2) ? std::ceil(f.y) : std::floor(f.y)),
                                          glm::dvec2(2.0 * kOctahedralScale));
            best = std::min(best, glm::length(octDecodeDouble(q) - n));
        }
        const double chosen = glm::length(octDecodeDouble({double(o[0].x), double(o[0].y)}) - n);
        return Verdict{o[0].x > 65534u || o[0].y > 65534u ? kInf : std::max(0.0, chosen - best) / (32 * kU)};
    };
    t.perturb = [](Inputs i) {
        i[0] = glm::vec4(glm::normalize(glm::vec3(i[0]) + glm::vec3(3e-4f, -2e-4f, 1e-4f)), 0.0f);
        return i;
    };
    expectParity(Fn::OCT_ENCODE, "octEncode", t);
}

// encodeColor against image/tonemap.h's srgbEncode: the code is the rounding of a value within
// 32 u (the float pow and the affine step) of srgbEncode(c) x levels, so it is within
// 0.5 + 32 u x levels of the exact value.
TEST(ShadingParity, EncodeColorIsTheRoundedSrgbCode) {
    ParityTable t;
    std::vector<float> cs = {0.0f, -1.0f, 2.0f, 0.0031308f, 0.003f, 1e-5f, 0.5f, 1.0f, 0.18f};
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    for (int k = 0; k < 60; ++k) cs.push_back(unit(rng));
    for (float levels : {255.0f, 65535.0f})
        for (std::size_t k = 0; k + 2 < cs.size(); k += 3) t.cases.push_back(in({cs[k], cs[k + 1], cs[k + 2], levels}));
    t.judge = [](const Inputs& i, const Outputs& o) {
        const double levels = i[0].w;
        Verdict v;
        for (int c = 0; c < 3; ++c) {
            const double exact = srgbEncode(i[0][c]) * levels;
            v.add(std::abs(double(o[0][c]) - exact) / (0.5 + 32 * kU * levels));
        }
        return v;
    };
    t.perturb = [](Inputs i) {
        for (int c = 0; c < 3; ++c) i[0][c] = i[0][c] * 0.98f + 0.02f;
        return i;
    };
    expectParity(Fn::ENCODE_COLOR, "encodeColor", t);
}

// decodeColor against srgbDecode(q / levels): relative 32 u (the division, the float pow).
TEST(ShadingParity, DecodeColorIsTheSrgbCurveOfTheCode) {
    ParityTable t;
    for (float levels : {255.0f, 65535.0f})
        for (float q : {0.0f, 1.0f, 2.0f, 10.0f, 11.0f, 100.0f, 128.0f, 200.0f, 254.0f, 255.0f})
            t.cases.push_back(in({q, q * levels / 255.0f, std::floor(levels - q), levels}));
    t.judge = [](const Inputs& i, const Outputs& o) {
        const double levels = i[0].w;
        const glm::dvec3 gl = floats3(o[0]);
        Verdict v;
        for (int c = 0; c < 3; ++c) v.add(excessOf(gl[c], srgbDecode(std::floor(double(i[0][c])) / levels), 32 * kU));
        return v;
    };
    t.perturb = [](Inputs i) {
        for (int c = 0; c < 3; ++c) i[0][c] += 1.0f;
        return i;
    };
    expectParity(Fn::DECODE_COLOR, "decodeColor", t);
}

// encodeUnorm: the rounding of clamp(v) x levels, within 0.5 + 2 u x levels of the exact value.
TEST(ShadingParity, EncodeUnormRoundsTheScaledValue) {
    ParityTable t;
    for (float levels : {255.0f, 65535.0f})
        for (float value : {0.0f, -0.5f, 1.5f, 1.0f, 0.5f, 0.1f, 0.333f, 0.999f, 1e-6f, 0.77f})
            t.cases.push_back(in({value, levels, 0, 0}));
    t.judge = [](const Inputs& i, const Outputs& o) {
        const double levels = i[0].y;
        const double exact = std::clamp(double(i[0].x), 0.0, 1.0) * levels;
        return Verdict{std::abs(double(o[0].x) - exact) / (0.5 + 2 * kU * levels)};
    };
    t.perturb = [](Inputs i) {
        i[0].x = i[0].x * 0.97f + 0.02f;
        return i;
    };
    expectParity(Fn::ENCODE_UNORM, "encodeUnorm", t);
}

}  // namespace
}  // namespace gbr::test
