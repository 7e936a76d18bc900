// Every lighting strategy against deferred-naive on random scenes (SPEC 5: all strategies give
// the same image up to float rounding; tiled with its lights culled on the CPU and on the GPU).
// Each seed draws a scene: a floor, a few objects (one
// sometimes right in front of the eye, across the near plane), a perspective camera with a
// finite or infinite far plane or an orthographic one, and 1 to 43 point and spot lights,
// ranged and unranged, with every falloff, cone angles from 0.5 to 90 degrees, placed
// anywhere, around the eye (the camera inside their volumes) and behind it, their volumes
// crossing the near and the far planes. Every seed is rendered at --cutoff 0 and 1e-3.
//
// Bound: 1e-5 of the peak linear radiance of the deferred-naive image. Every strategy runs the
// same addLocalLight on the same float inputs (forward on the rasteriser's interpolants, which
// the full G-buffer stores as 32-bit floats), and culling may drop a light only where that
// function gives it exactly zero; tiled and clustered add their lights in deferred-naive's
// order, volumes blend them one by one, so what remains is float rounding of up to 43 terms
// summed in another order, about 43 x 2^-24 = 2.6e-6 of the peak at worst. A light missing
// from a list costs far more: the misses this test found lost 3.3e-5 to all of the peak
// (docs/light-culling.md, "Exactness on random scenes").
//
// GBR_CULLING_SEEDS=N runs seeds 0 .. N-1 instead of the CI's 200 (the long run);
// GBR_CULLING_SEED=S runs seed S alone (what a failure prints), GBR_CULLING_VERBOSE=1 prints
// its camera and lights, GBR_CULLING_ONLY=K keeps its light K alone.
#include "support/strategy_scenes.h"

#include "scene/light_generator.h"

#include <glm/gtc/matrix_transform.hpp>

#include <cstdio>
#include <cstdlib>
#include <string>

namespace gbr::test {
namespace {

constexpr int kWidth = 96;
constexpr int kHeight = 54;
constexpr int kCiSeeds = 200;
constexpr double kBound = 1e-5;  // of the peak; see the header

struct Draw {
    SplitMix64 random;
    explicit Draw(std::uint64_t seed) : random(seed * 0x9e3779b97f4a7c15ull + 12345) {}
    double between(double a, double b) { return a + (b - a) * random.nextUnit(); }
    bool chance(double p) { return random.nextUnit() < p; }
    int upTo(int n) { return int(random.nextUnit() * n); }  // 0 .. n-1
    glm::dvec3 unit() {
        for (;;) {
            const glm::dvec3 v(between(-1, 1), between(-1, 1), between(-1, 1));
            const double l = glm::length(v);
            if (l > 0.05 && l <= 1.0) return v / l;
        }
    }
};

// The camera's right and up vectors (SPEC 2).
void cameraBasis(const Camera& c, glm::dvec3& right, glm::dvec3& up) {
    right = glm::normalize(glm::cross(c.forward, c.up));
    up = glm::cross(right, c.forward);
}

Light randomLight(Draw& draw, const Camera& camera) {
    Light l;
    l.type = draw.chance(0.5) ? LightType::Point : LightType::Spot;
    glm::dvec3 right, up;
    cameraBasis(camera, right, up);
    const double where = draw.random.nextUnit();
    if (where < 0.45) {  // anywhere over the floor
        l.position = {draw.between(-7, 7), draw.between(0.05, 3.5), draw.between(-7, 7)};
    } else if (where < 0.7) {  // around the eye: the camera inside the light's volume
        l.position = camera.position + draw.unit() * draw.between(0.0, 1.5);
    } else {  // behind the eye
        l.position = camera.position - camera.forward * draw.between(0.2, 5.0) +
                     right * draw.between(-2.5, 2.5) + up * draw.between(-2.5, 2.5);
    }
    l.intensity = glm::dvec3(draw.between(0.02, 2.0), draw.between(0.02, 2.0), draw.between(0.02, 2.0));
    switch (draw.upTo(5)) {
        case 0: l.attenuation = {1, 0, 1}; break;
        case 1: l.attenuation = {0, 0, 1}; break;
        case 2: l.attenuation = {1, 0.7, 0.3}; break;
        case 3: l.attenuation = {1, 0, 0}; break;  // no falloff: bounded by the range or nothing
        default: l.attenuation = {draw.between(0, 1), draw.between(0, 1), draw.between(0, 2)}; break;
    }
    if (draw.chance(0.5)) l.range = draw.between(0.2, 8.0);
    // Towards the view or anywhere.
    l.direction = draw.chance(0.5) ? draw.unit()
                                   : glm::normalize(camera.forward * 3.0 + draw.unit() * 2.0 + glm::dvec3(0, -1, 0));
    const double angle = draw.random.nextUnit();
    l.cutoff_deg = angle < 0.1 ? draw.between(0.5, 3.0) : angle < 0.2 ? 90.0 : draw.between(3.0, 90.0);
    if (draw.chance(0.3)) l.inner_deg = l.cutoff_deg * draw.between(0.0, 0.95);
    l.exponent = draw.between(0.5, 8.0);
    return l;
}

Scene randomScene(std::uint64_t seed) {
    Draw draw(seed);
    Scene s = floorScene(kWidth, kHeight, 16.0);
    s.ambient = glm::dvec3(draw.chance(0.5) ? 0.0 : 0.02);
    Camera& c = s.camera;
    c.position = {draw.between(-5, 5), draw.between(0.3, 4.0), draw.between(-5, 5)};
    const glm::dvec3 target(draw.between(-2, 2), draw.between(0.0, 1.0), draw.between(-2, 2));
    c.forward = glm::normalize(target - c.position);
    c.up = {0, 1, 0};
    if (draw.chance(0.25)) {
        c.projection = Projection::Orthographic;
        c.ortho_half_height = draw.between(0.8, 5.0);
    } else {
        c.fov_y_deg = draw.between(25.0, 110.0);
    }
    c.near = draw.between(0.05, 0.6);
    c.far = draw.chance(0.3) ? std::numeric_limits<double>::infinity() : draw.between(4.0, 30.0);
    // A few objects; sometimes one just in front of the eye, so it crosses the near plane.
    const int objects = draw.upTo(4);
    for (int k = 0; k < objects; ++k) {
        const PrimitiveKind kind = PrimitiveKind(1 + draw.upTo(4));
        const glm::dvec3 at(draw.between(-4, 4), draw.between(0.0, 1.0), draw.between(-4, 4));
        addInstance(s, addMesh(s, kind, kind == PrimitiveKind::Cube ? 0 : 16),
                    glm::scale(glm::translate(glm::dmat4(1.0), at), glm::dvec3(draw.between(0.3, 1.5))), 1);
    }
    if (draw.chance(0.3)) {
        const glm::dvec3 at = c.position + c.forward * (c.near + draw.between(-0.2, 0.6));
        addInstance(s, addMesh(s, PrimitiveKind::Sphere, 16),
                    glm::scale(glm::translate(glm::dmat4(1.0), at), glm::dvec3(draw.between(0.2, 0.8))), 0);
    }
    const int lights = 1 + draw.upTo(40);
    for (int k = 0; k < lights; ++k) s.lights.push_back(randomLight(draw, c));
    // The external check's case in every other seed: ranged point lights about 2.5 m behind
    // the eye, range about 5, reaching into the view, off the axis so that their mirror images
    // project inside tiles rather than onto the boundaries of the centre column and row.
    if (seed % 2 == 0) {
        glm::dvec3 right, up;
        cameraBasis(c, right, up);
        for (int k = 0; k < 3; ++k) {
            Light behind;
            behind.position = c.position - c.forward * draw.between(1.5, 3.5) + right * draw.between(-1.5, 1.5) +
                              up * draw.between(-1.0, 1.0);
            behind.intensity = glm::dvec3(draw.between(0.2, 1.0));
            behind.attenuation = draw.chance(0.5) ? glm::dvec3(1, 0, 0) : glm::dvec3(1, 0, 1);
            behind.range = draw.between(4.0, 6.0);
            s.lights.push_back(behind);
        }
    }
    return s;
}

struct Worst {
    double difference = 0.0;  // of the peak
    int x = 0, y = 0;
};

Worst worstDifference(const ImageRGBA& a, const ImageRGBA& b, double peak) {
    Worst w;
    for (int y = 0; y < a.height; ++y)
        for (int x = 0; x < a.width; ++x) {
            const float* p = a.at(x, y);
            const float* q = b.at(x, y);
            for (int ch = 0; ch < 4; ++ch) {
                const double d = std::abs(double(p[ch]) - double(q[ch])) / peak;
                if (d > w.difference) w = {d, x, y};
            }
        }
    return w;
}

// The scene's camera and lights, for GBR_CULLING_VERBOSE.
void describe(const Scene& s) {
    const Camera& c = s.camera;
    std::printf("camera %s at (%g, %g, %g) forward (%g, %g, %g), fov %g, half-height %g, near %g, far %g\n",
                c.projection == Projection::Orthographic ? "orthographic" : "perspective", c.position.x,
                c.position.y, c.position.z, c.forward.x, c.forward.y, c.forward.z, c.fov_y_deg, c.ortho_half_height,
                c.near, c.far);
    for (const Light& l : s.lights)
        std::printf("  %s at (%g, %g, %g) dir (%g, %g, %g) I (%g, %g, %g) att (%g, %g, %g) range %g cutoff %g inner %g\n",
                    l.type == LightType::Spot ? "spot" : "point", l.position.x, l.position.y, l.position.z,
                    l.direction.x, l.direction.y, l.direction.z, l.intensity.r, l.intensity.g, l.intensity.b,
                    l.attenuation.x, l.attenuation.y, l.attenuation.z, l.range.value_or(-1.0), l.cutoff_deg,
                    l.inner_deg.value_or(-1.0));
}

// Renders one seed at both cutoffs with every strategy; returns the worst difference and
// reports each failure with the seed and how to rerun it.
double checkSeed(std::uint64_t seed) {
    Scene scene = randomScene(seed);
    if (const char* only = std::getenv("GBR_CULLING_ONLY")) {
        const std::size_t k = std::strtoull(only, nullptr, 10);
        if (k >= scene.lights.size()) {
            ADD_FAILURE() << "GBR_CULLING_ONLY=" << only << ": seed " << seed << " has " << scene.lights.size()
                          << " lights";
            return 1.0;
        }
        const Light keep = scene.lights[k];
        scene.lights = {keep};
    }
    Renderer& renderer = sharedRenderer();
    if (auto ok = renderer.setScene(scene); !ok) {
        ADD_FAILURE() << "seed " << seed << ": " << ok.error().message;
        return 1.0;
    }
    const FrameInput input = frameInputOf(scene);
    if (std::getenv("GBR_CULLING_VERBOSE")) describe(scene);
    double worst = 0.0;
    for (double cutoff : {0.0, 1e-3}) {
        // Tiled runs with either culling: the CPU's lists and the GPU's (tiled_lighting.comp).
        struct Variant {
            LightingStrategy strategy;
            LightCulling culling;
            const char* name;
        };
        const auto render = [&](const Variant& v) {
            auto frame = renderer.renderFrame(input, {.strategy = v.strategy, .cutoff = cutoff, .culling = v.culling});
            if (!frame) {
                ADD_FAILURE() << "seed " << seed << ", " << v.name << ": " << frame.error().message;
                return FrameResult{};
            }
            return std::move(*frame);
        };
        const FrameResult naive = render({LightingStrategy::DeferredNaive, LightCulling::Auto, "deferred-naive"});
        const double peak = peakOf(naive.radiance);
        if (!(peak > 0.0)) continue;  // nothing lit and no ambient: nothing to compare
        for (const Variant& v : {Variant{LightingStrategy::Forward, LightCulling::Auto, "forward"},
                                 Variant{LightingStrategy::Volumes, LightCulling::Auto, "volumes"},
                                 Variant{LightingStrategy::Tiled, LightCulling::Cpu, "tiled/cpu"},
                                 Variant{LightingStrategy::Tiled, LightCulling::Gpu, "tiled/gpu"},
                                 Variant{LightingStrategy::Clustered, LightCulling::Auto, "clustered"}}) {
            const FrameResult other = render(v);
            if (other.radiance.pixels.size() != naive.radiance.pixels.size()) {
                ADD_FAILURE() << "seed " << seed << ", " << v.name << ": no image";
                continue;
            }
            const Worst w = worstDifference(other.radiance, naive.radiance, peak);
            worst = std::max(worst, w.difference);
            EXPECT_LE(w.difference, kBound)
                << "seed " << seed << ", " << v.name << ", cutoff " << cutoff << ": pixel (" << w.x
                << ", " << w.y << ") differs from deferred-naive by " << w.difference << " of the peak " << peak
                << " (" << scene.lights.size() << " lights); rerun with GBR_CULLING_SEED=" << seed
                << " ./test_culling_randomized (GBR_CULLING_VERBOSE=1 prints the scene)";
        }
    }
    return worst;
}

TEST(CullingRandomized, EveryStrategyMatchesDeferredNaive) {
    std::uint64_t first = 0, count = kCiSeeds;
    if (const char* one = std::getenv("GBR_CULLING_SEED")) {
        first = std::strtoull(one, nullptr, 10);
        count = 1;
    } else if (const char* many = std::getenv("GBR_CULLING_SEEDS")) {
        count = std::strtoull(many, nullptr, 10);
        ASSERT_GT(count, 0u) << "GBR_CULLING_SEEDS=" << many << " is not a positive number of seeds";
    }
    double worst = 0.0;
    std::uint64_t worst_seed = first;
    for (std::uint64_t seed = first; seed < first + count; ++seed) {
        const double w = checkSeed(seed);
        if (w > worst) worst = w, worst_seed = seed;
    }
    std::printf("[ culling  ] %llu seeds from %llu: worst difference %.3g of the peak (seed %llu)\n",
                (unsigned long long)count, (unsigned long long)first, worst, (unsigned long long)worst_seed);
}

}  // namespace
}  // namespace gbr::test
