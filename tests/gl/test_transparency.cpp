// The forward transparency pass against values computed here from SPEC 4 and 5 alone: "over"
// compositing C = a C_t + (1 - a) C_behind, back-to-front order whatever the submission order,
// the depth test against opaque surfaces, and the CPU reference on a small mixed scene.
//
// Tolerances: the GPU shades in 32-bit float (each term good to ~1e-7 relative, see
// test_analytic_pixels.cpp) and blends in 32-bit float (one multiply-add per layer, a few
// ulps); 1e-5 relative plus 1e-7 absolute leaves a wide margin for that and still catches any
// wrong factor or order (the order tests below differ by > 0.05 when layers are swapped).
#include "support/gl_test_support.h"

#include "passes/transparency_pass.h"
#include "reference/reference_renderer.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <array>

namespace gbr::test {
namespace {

constexpr double kRelTol = 1e-5;
constexpr double kAbsTol = 1e-7;

void expectColorNear(const glm::vec4& got, const glm::dvec3& want, const std::string& where) {
    for (int c = 0; c < 3; ++c)
        ASSERT_NEAR(got[c], want[c], kAbsTol + kRelTol * std::abs(want[c])) << where << " channel " << c;
}

Material matte(glm::dvec3 color) { return matteMaterial(color); }

// An unlit layer: only emission, so C_t is exactly its emission.
Material glow(glm::dvec3 emission, double opacity) {
    Material m;
    m.name = "glow";
    m.k_ambient = 0.0;
    m.k_diffuse = 0.0;
    m.k_specular = 0.0;
    m.emission = emission;
    m.opacity = opacity;
    return m;
}

// A unit plane turned to face +z (towards a camera on the +z axis), centred at `centre`.
glm::dmat4 facingCamera(glm::dvec3 centre, glm::dvec2 size) {
    glm::dmat4 t = glm::translate(glm::dmat4(1.0), centre);
    t = glm::rotate(t, glm::radians(90.0), glm::dvec3(1, 0, 0));
    return glm::scale(t, glm::dvec3(size.x, 1.0, size.y));
}

TEST(Transparency, QuadOverLitPlaneIsOpacityTimesItsColourPlusTheRestOfThePlane) {
    Scene s = emptyScene(64, 48);
    const glm::dvec3 floor_color(0.5, 0.6, 0.7), quad_color(0.9, 0.3, 0.1);
    const double opacity = 0.35;
    const int floor = addMaterial(s, matte(floor_color));
    Material q = matte(quad_color);
    q.opacity = opacity;
    const int quad = addMaterial(s, q);
    const int plane = addMesh(s, PrimitiveKind::Plane, 1);
    addInstance(s, plane, glm::scale(glm::dmat4(1.0), glm::dvec3(100, 1, 100)), floor);
    // A 2 m square 0.5 m above the floor, also facing up, so the same light hits both.
    addInstance(s, plane, glm::scale(glm::translate(glm::dmat4(1.0), glm::dvec3(0, 0.5, 0)), glm::dvec3(2, 1, 2)), quad);
    lookAt(s, {0.0, 3.0, 3.0}, {0.0, 0.0, 0.0});
    s.ambient = glm::dvec3(0.2, 0.3, 0.4);
    const double theta = glm::radians(30.0);
    Light light;
    light.type = LightType::Directional;
    light.direction = glm::dvec3(std::sin(theta), -std::cos(theta), 0.0);
    light.intensity = glm::dvec3(1.0, 0.8, 1.5);
    s.lights.push_back(light);

    // SPEC 4.2 for a horizontal surface under this light, then SPEC 5's "over".
    auto lit = [&](glm::dvec3 c) { return 0.6 * c * light.intensity * std::cos(theta) + 0.1 * s.ambient * c; };
    const glm::dvec3 behind = lit(floor_color), layer = lit(quad_color);
    const glm::dvec3 want = opacity * layer + (1.0 - opacity) * behind;

    for (LightingStrategy strategy : {LightingStrategy::DeferredNaive, LightingStrategy::Forward}) {
        const FrameResult frame = renderOrFail(s, {.strategy = strategy, .cutoff = 0.0});
        EXPECT_TRUE(frame.plan.runs("transparency"));
        int inside = 0, outside = 0;
        for (int j = 0; j < s.image.height; ++j)
            for (int i = 0; i < s.image.width; ++i) {
                const Ray ray = pixelRay(s, i, j);
                if (ray.direction.y >= -1e-3) continue;
                const glm::dvec3 on_quad = hitPlaneY(ray, 0.5);
                const double edge = std::max(std::abs(on_quad.x), std::abs(on_quad.z));
                if (std::abs(edge - 1.0) < 0.05) continue;  // within a pixel of the quad's edge
                const glm::vec4 got = pixel(frame.radiance, i, j);
                const std::string where = std::string(strategyName(strategy)) + " pixel " +
                                          std::to_string(i) + "," + std::to_string(j);
                expectColorNear(got, edge < 1.0 ? want : behind, where);
                ASSERT_EQ(got.a, 1.0f) << where << ": alpha over an opaque surface stays 1";
                ++(edge < 1.0 ? inside : outside);
            }
        EXPECT_GT(inside, 100);
        EXPECT_GT(outside, 100);
    }
}

TEST(Transparency, OverTheBackgroundAlphaIsOneMinusTheProductOfOneMinusAlphas) {
    Scene s = emptyScene(32, 32);
    s.image.background = glm::dvec3(0.1, 0.2, 0.3);
    const int plane = addMesh(s, PrimitiveKind::Plane, 1);
    const glm::dvec3 e1(0.8, 0.2, 0.1), e2(0.1, 0.9, 0.4);
    addInstance(s, plane, facingCamera({0, 0, -1}, {4, 4}), addMaterial(s, glow(e1, 0.5)));
    addInstance(s, plane, facingCamera({0, 0, 0}, {4, 4}), addMaterial(s, glow(e2, 0.25)));
    lookAt(s, {0, 0, 3}, {0, 0, 0});
    const FrameResult frame = renderOrFail(s);
    const glm::vec4 got = pixel(frame.radiance, 16, 16);
    const glm::dvec3 want = 0.25 * e2 + 0.75 * (0.5 * e1 + 0.5 * s.image.background);
    expectColorNear(got, want, "centre");
    EXPECT_NEAR(got.a, 1.0 - (1.0 - 0.5) * (1.0 - 0.25), 1e-7);
}

// Three overlapping layers, offset sideways so pixels see every subset of them, submitted
// in scrambled order; the expected pixel is composited here per pixel from the ray hits.
TEST(Transparency, ThreeLayersInScrambledOrderCompositeBackToFront) {
    Scene s = emptyScene(96, 64);
    s.image.background = glm::dvec3(0.05, 0.1, 0.15);
    struct Layer {
        double z, x;
        glm::dvec3 emission;
        double opacity;
    };
    const std::array<Layer, 3> layers = {{{-1.0, -0.6, {0.9, 0.1, 0.1}, 0.6},
                                          {0.0, 0.0, {0.1, 0.9, 0.1}, 0.5},
                                          {1.0, 0.6, {0.1, 0.1, 0.9}, 0.4}}};
    const int plane = addMesh(s, PrimitiveKind::Plane, 1);
    const int submit[3] = {1, 2, 0};  // neither front to back nor back to front
    for (int k : submit)
        addInstance(s, plane, facingCamera({layers[k].x, 0, layers[k].z}, {2.0, 2.0}),
                    addMaterial(s, glow(layers[k].emission, layers[k].opacity)));
    lookAt(s, {0, 0, 6}, {0, 0, 0});

    // The draw order the pass uses: farthest first, whatever the submission order.
    auto resources_order = [&] {
        std::vector<SurfaceDraw> draws;
        for (const Instance& i : s.instances) {
            SurfaceDraw d;
            d.mesh = i.mesh;
            d.transform = i.transform;
            d.transparent = true;
            draws.push_back(d);
        }
        const ViewSetup view = makeViewSetup(s.camera, s.image.width, s.image.height);
        return transparentDrawOrder(s, draws, view.view);
    }();
    EXPECT_EQ(resources_order, (std::vector<std::size_t>{2, 0, 1}));

    for (LightingStrategy strategy : {LightingStrategy::DeferredNaive, LightingStrategy::Forward}) {
        const FrameResult frame = renderOrFail(s, {.strategy = strategy});
        int checked = 0, multi = 0, order_matters = 0;
        for (int j = 0; j < s.image.height; ++j)
            for (int i = 0; i < s.image.width; ++i) {
                const Ray ray = pixelRay(s, i, j);
                glm::dvec3 sorted = s.image.background, submitted = s.image.background;
                bool near_edge = false;
                int covering = 0;
                for (int k = 0; k < 3; ++k) {  // layers are listed back to front
                    const Layer& l = layers[std::size_t(k)];
                    const glm::dvec3 p = ray.origin + ray.direction * ((l.z - ray.origin.z) / ray.direction.z);
                    const double edge = std::max(std::abs(p.x - l.x), std::abs(p.y));
                    if (std::abs(edge - 1.0) < 0.06) near_edge = true;  // about a pixel
                    if (edge < 1.0) {
                        sorted = l.opacity * l.emission + (1.0 - l.opacity) * sorted;
                        ++covering;
                    }
                }
                for (int k : submit) {  // what an unsorted pass would give
                    const Layer& l = layers[std::size_t(k)];
                    const glm::dvec3 p = ray.origin + ray.direction * ((l.z - ray.origin.z) / ray.direction.z);
                    if (std::max(std::abs(p.x - l.x), std::abs(p.y)) < 1.0)
                        submitted = l.opacity * l.emission + (1.0 - l.opacity) * submitted;
                }
                if (near_edge) continue;
                expectColorNear(pixel(frame.radiance, i, j), sorted,
                                std::string(strategyName(strategy)) + " pixel " + std::to_string(i) +
                                    "," + std::to_string(j));
                ++checked;
                if (covering >= 2) ++multi;
                if (glm::length(sorted - submitted) > 0.05) ++order_matters;
            }
        EXPECT_GT(checked, 2000);
        EXPECT_GT(multi, 200) << "too few pixels with overlapping layers";
        EXPECT_GT(order_matters, 100) << "the scene must be one where the order changes pixels";
    }
}

TEST(Transparency, BehindAnOpaqueSurfaceItIsHiddenInFrontItTints) {
    Scene s = emptyScene(48, 48);
    const int plane = addMesh(s, PrimitiveKind::Plane, 1);
    const glm::dvec3 wall_emission(0.2, 0.5, 0.8), tint(1.0, 0.5, 0.0);
    addInstance(s, plane, facingCamera({0, 0, 0}, {2, 2}), addMaterial(s, glow(wall_emission, 1.0)));
    lookAt(s, {0, 0, 4}, {0, 0, 0});
    const FrameResult wall_only = renderOrFail(s);

    Scene behind = s;
    addInstance(behind, plane, facingCamera({0, 0, -0.5}, {3, 3}), addMaterial(behind, glow(tint, 0.5)));
    Scene in_front = s;
    addInstance(in_front, plane, facingCamera({0, 0, 0.5}, {3, 3}), addMaterial(in_front, glow(tint, 0.5)));
    for (LightingStrategy strategy : {LightingStrategy::DeferredNaive, LightingStrategy::Forward}) {
        const FrameResult hidden = renderOrFail(behind, {.strategy = strategy});
        const FrameResult tinted = renderOrFail(in_front, {.strategy = strategy});
        const glm::vec4 centre_wall = pixel(wall_only.radiance, 24, 24);
        ASSERT_EQ(centre_wall.a, 1.0f);
        // Hidden: the depth test rejects every fragment, so the pixel is exactly the wall's.
        EXPECT_EQ(pixel(hidden.radiance, 24, 24), centre_wall) << strategyName(strategy);
        expectColorNear(pixel(tinted.radiance, 24, 24), 0.5 * tint + 0.5 * glm::dvec3(wall_emission),
                        std::string(strategyName(strategy)) + " tinted centre");
        // Beside the wall (column 11 sees the larger layer but not the wall) the layer behind
        // shows over the background.
        ASSERT_EQ(pixel(wall_only.radiance, 11, 24).a, 0.0f);
        const glm::vec4 beside = pixel(hidden.radiance, 11, 24);
        EXPECT_NEAR(beside.r, 0.5 * tint.r, 1e-6);
        EXPECT_NEAR(beside.a, 0.5, 1e-7);
    }
}

TEST(Transparency, MeshOrderingHelpers) {
    EXPECT_TRUE(meshIsPlanar(makePrimitive(PrimitiveKind::Plane, 4)));
    EXPECT_FALSE(meshIsPlanar(makePrimitive(PrimitiveKind::Sphere, 8)));
    const Mesh cube = makePrimitive(PrimitiveKind::Cube, 1);
    const glm::dmat4 model_view = glm::translate(glm::dmat4(1.0), glm::dvec3(0, 0, -5));
    const auto sorted = trianglesBackToFront(cube, model_view);
    ASSERT_EQ(sorted.size(), cube.indices.size());
    double previous = 1e300;
    for (std::size_t t = 0; t < sorted.size(); t += 3) {
        double depth = 0.0;
        for (int c = 0; c < 3; ++c) depth += viewDepth(model_view, glm::dvec3(cube.vertices[sorted[t + c]].position));
        EXPECT_LE(depth, previous + 1e-12) << "triangle " << t / 3 << " is nearer than the next";
        previous = depth;
    }
}

// Against the CPU reference (SPEC 8), which composites every transparent hit per pixel in
// exact order: a double-sided transparent sphere (its back half must be drawn before its
// front half: the per-triangle sort), a transparent cube and an opaque floor and cylinder.
// Measured (160x120, egl and osmesa alike): max abs error 7.6e-7 over every pixel, float
// against double shading of O(1) radiance. Bound: 1e-5, the shading bound of
// test_analytic_pixels.cpp; a wrong order or blend factor errs by > 1e-2 here.
TEST(Transparency, AgreesWithTheCpuReference) {
    Scene s = emptyScene(160, 120);
    s.image.background = glm::dvec3(0.05, 0.05, 0.08);
    s.ambient = glm::dvec3(0.1);
    const int plane = addMesh(s, PrimitiveKind::Plane, 1);
    const int sphere = addMesh(s, PrimitiveKind::Sphere, 32);
    const int cube = addMesh(s, PrimitiveKind::Cube, 1);
    const int cylinder = addMesh(s, PrimitiveKind::Cylinder, 24);
    Material floor = matte({0.6, 0.6, 0.6});
    floor.k_specular = 0.2;
    floor.k_diffuse = 0.6;
    Material glass = matte({0.3, 0.6, 0.9});
    glass.opacity = 0.4;
    glass.double_sided = true;
    glass.k_specular = 0.3;
    glass.shininess = 20;
    Material amber = matte({0.9, 0.6, 0.1});
    amber.opacity = 0.6;
    addInstance(s, plane, glm::scale(glm::dmat4(1.0), glm::dvec3(8, 1, 8)), addMaterial(s, floor));
    addInstance(s, cylinder, glm::translate(glm::dmat4(1.0), glm::dvec3(0.2, 0.5, -1.5)), addMaterial(s, matte({0.2, 0.8, 0.3})));
    addInstance(s, sphere, glm::scale(glm::translate(glm::dmat4(1.0), glm::dvec3(-0.5, 0.7, 0)), glm::dvec3(1.3)), addMaterial(s, glass));
    addInstance(s, cube, glm::rotate(glm::translate(glm::dmat4(1.0), glm::dvec3(0.9, 0.4, 0.6)), 0.5, glm::dvec3(0, 1, 0)), addMaterial(s, amber));
    lookAt(s, {0, 2.0, 4.0}, {0, 0.4, 0});
    Light key;
    key.type = LightType::Directional;
    key.direction = glm::normalize(glm::dvec3(-0.3, -1, -0.5));
    key.intensity = glm::dvec3(0.8);
    s.lights.push_back(key);
    Light fill;
    fill.type = LightType::Point;
    fill.position = {1.0, 1.5, 1.5};
    fill.intensity = {0.8, 0.7, 0.6};
    s.lights.push_back(fill);

    const FrameResult gl = renderOrFail(s, {.cutoff = 0.0, .write_ids = true});
    auto ref = renderReference(s, {.cutoff = 0.0, .progress = false, .terms = false, .ids = true});
    ASSERT_TRUE(ref) << ref.error().message;
    const auto* R = ref->find("R");
    const auto* G = ref->find("G");
    const auto* B = ref->find("B");
    const auto* A = ref->find("A");
    const auto* object = ref->find("object.X");
    ASSERT_TRUE(R && G && B && A && object);
    // Both sample each pixel at its centre, so even the transparent silhouettes agree; only
    // pixels whose opaque surface differs (a centre exactly on an edge, where the fill rule
    // and the ray test may pick different triangles) are left out, and counted.
    double worst = 0.0;
    int compared = 0, id_mismatch = 0;
    for (std::size_t p = 0; p < gl.object_ids.size(); ++p) {
        if (object->values[p] != gl.object_ids[p]) {
            ++id_mismatch;
            continue;
        }
        const float* c = &gl.radiance.pixels[4 * p];
        worst = std::max({worst, std::abs(double(c[0]) - R->values[p]), std::abs(double(c[1]) - G->values[p]),
                          std::abs(double(c[2]) - B->values[p]), std::abs(double(c[3]) - A->values[p])});
        ++compared;
    }
    std::printf("transparency vs reference: max abs %.3g over %d pixels (%d with another opaque surface left out)\n",
                worst, compared, id_mismatch);
    EXPECT_LT(worst, 1e-5);
    EXPECT_LT(id_mismatch, 20);
}

}  // namespace
}  // namespace gbr::test
