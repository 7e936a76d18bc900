// SPEC 4.5's exact visibility in the reference (reference/shadow_rays.h), against shadows
// that can be written down: a sphere's ellipse under a directional light, a square's
// quadrilateral under a spot, an unoccluded plane at grazing light, a blended occluder (no
// shadow), an alpha-masked one (a shadow only where alpha passes); and the ray offset rule.
//
// Every image is 160x90 seen straight down through an orthographic camera, so a pixel covers
// the same kFootprint metres of floor everywhere. A floor pixel is classified by its centre's
// point P (ReferencePixel::position, double): the analytic shadow says whether P is shadowed,
// and pixels within the edge band of 1.5 pixels (plus the sphere's tessellation) of the
// analytic boundary are left out: a pixel's centre decides it, and a pixel that straddles the
// boundary may go either way. Outside the band no pixel may be misclassified.
#include "reference/reference_renderer.h"
#include "reference/scene_geometry.h"
#include "reference/shadow_rays.h"
#include "scene/primitives.h"
#include "support/top_down_camera.h"

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <functional>
#include <numbers>

namespace gbr {
namespace {

constexpr int kWidth = 160;
constexpr int kHeight = 90;
constexpr double kHalfHeight = 2.5;                      // ortho: the image spans 5 m vertically
constexpr double kFootprint = 2.0 * kHalfHeight / kHeight;  // metres of floor per pixel
constexpr double kBand = 1.5 * kFootprint;
constexpr int kFloorObject = 0;

int addMesh(Scene& s, Mesh mesh, const glm::dmat4& transform, int material, int object) {
    mesh.material = material;
    s.meshes.push_back(std::move(mesh));
    s.instances.push_back(Instance{.mesh = int(s.meshes.size()) - 1, .transform = transform, .object = object});
    return object;
}

// A 24 m floor (8 x 8 quads, so shadow rays start beside shared edges) at y = `floor_y`,
// the camera 10 m above looking down, image x along +x and image up along -z.
Scene floorScene(glm::dvec3 origin = glm::dvec3(0.0)) {
    Scene s;
    s.image.width = kWidth;
    s.image.height = kHeight;
    test::lookStraightDown(s.camera, origin, kHalfHeight);
    s.ambient = {0.2, 0.2, 0.2};
    s.materials.push_back(Material{});
    addMesh(s, makePrimitive(PrimitiveKind::Plane, 8),
            glm::scale(glm::translate(glm::dmat4(1.0), origin), glm::dvec3(24.0, 1.0, 24.0)), 0, kFloorObject);
    return s;
}

Light directionalShadow(glm::dvec3 travel) {
    Light l;
    l.type = LightType::Directional;
    l.direction = glm::normalize(travel);
    l.shadow.casts = true;
    return l;
}

// An axis-aligned horizontal rectangle at height h: x in [x0, x1], z in [z0, z1].
struct Rect {
    double x0, x1, z0, z1, h;
    // The distance of (x, z) to the nearest edge line, > 0 inside: never more than the true
    // distance to the boundary (at a corner the true one is larger).
    double inset(double x, double z) const { return std::min({x - x0, x1 - x, z - z0, z1 - z}); }
};

Mesh quad(const Rect& r, float alpha = 1.0f) {
    Mesh m;
    m.name = "quad";
    const glm::vec3 n(0.0f, 1.0f, 0.0f);
    for (glm::dvec3 p : {glm::dvec3(r.x0, r.h, r.z0), glm::dvec3(r.x0, r.h, r.z1), glm::dvec3(r.x1, r.h, r.z1),
                         glm::dvec3(r.x1, r.h, r.z0)})
        m.vertices.push_back(Vertex{.position = glm::vec3(p), .normal = n, .color = glm::vec4(1.0f, 1.0f, 1.0f, alpha)});
    m.indices = {0, 1, 2, 0, 2, 3};  // counter-clockwise seen from above
    return m;
}

// What the analytic shadow says about a floor point: shadowed or not, and its distance (a
// lower bound) to the shadow's boundary on the floor.
struct Expected {
    bool shadowed = false;
    double distance = 0.0;
};

struct Tally {
    int shadowed = 0, lit = 0, band = 0, misclassified = 0;
};

// Renders `scene` and compares each floor pixel's shadowed count (0 or 1: one shadow-casting
// light) with `expected`, outside the band of `band` metres.
Tally classify(const Scene& scene, const std::function<Expected(const glm::dvec3&)>& expected,
               double band = kBand) {
    ReferenceOptions options;
    options.progress = false;
    auto renderer = ReferenceRenderer::make(scene, options);
    EXPECT_TRUE(renderer) << renderer.error().message;
    Tally t;
    if (!renderer) return t;
    for (int j = 0; j < kHeight; ++j)
        for (int i = 0; i < kWidth; ++i) {
            const ReferencePixel p = renderer->pixel(i, j);
            if (p.object != kFloorObject) continue;
            const Expected e = expected(p.position);
            if (e.distance < band) {
                ++t.band;
                continue;
            }
            (e.shadowed ? t.shadowed : t.lit) += 1;
            if ((p.shadowed == 1) != e.shadowed) {
                if (t.misclassified < 5)
                    ADD_FAILURE() << "pixel (" << i << ", " << j << ") at P = (" << p.position.x << ", "
                                  << p.position.z << "): shadowed " << p.shadowed << ", expected "
                                  << e.shadowed << " (" << e.distance << " m from the boundary)";
                ++t.misclassified;
            }
            // V multiplies the diffuse and specular terms; the ambient is never shadowed.
            if (p.shadowed == 1) {
                EXPECT_EQ(p.diffuse, glm::dvec3(0.0));
            }
            EXPECT_GT(p.ambient.r, 0.0);
        }
    return t;
}

// The shadow of rectangle r on the floor y = 0 seen from a floor point p, for rays towards the
// light through q(p) on the rectangle's plane; `shrink` = |dq| / |dp| (1 for parallel rays, the
// central projection's factor for a spot).
Expected rectShadow(const Rect& r, const glm::dvec3& q, double shrink) {
    const double inset = r.inset(q.x, q.z);
    return {inset > 0.0, std::abs(inset) / shrink};
}

TEST(ReferenceShadows, SphereUnderDirectionalLightCastsItsEllipse) {
    Scene s = floorScene();
    const glm::dvec3 centre(-0.8, 1.0, 0.0);
    const double radius = 0.5;
    const int segments = 96;
    addMesh(s, makePrimitive(PrimitiveKind::Sphere, segments),
            glm::scale(glm::translate(glm::dmat4(1.0), centre), glm::dvec3(2.0 * radius)), 0, 1);
    const Light light = directionalShadow({1.5, -1.0, 0.3});
    s.lights.push_back(light);
    const glm::dvec3 w = -light.direction;  // towards the light
    // The tessellated sphere lies within r (1 - cos(pi / segments))^2-ish of the true one; twice
    // the ring's sagitta bounds it.
    const double tessellation = 2.0 * radius * (1.0 - std::cos(std::numbers::pi / segments));
    // P is in the shadow when the ray P + t w (t > 0) passes within r of the centre: the
    // cylinder around the light's direction cut by the floor, an ellipse. Moving P moves the
    // ray as much, so |d - r| bounds P's distance to the boundary from below.
    const Tally t = classify(s, [&](const glm::dvec3& p) {
        const glm::dvec3 v = centre - p;
        const double along = glm::dot(v, w);
        const double d = std::sqrt(std::max(0.0, glm::dot(v, v) - along * along));
        return Expected{along > 0.0 && d < radius, std::abs(d - radius)};
    }, kBand + tessellation);
    EXPECT_EQ(t.misclassified, 0);
    // The ellipse's area, pi r^2 / cos(theta), is about 470 pixels; the band takes its rim.
    EXPECT_GT(t.shadowed, 250) << "the shadow must be there to be tested";
    EXPECT_GT(t.lit, 10000);
    EXPECT_LT(t.band, 400);
}

TEST(ReferenceShadows, SquareUnderSpotCastsItsQuadrilateral) {
    Scene s = floorScene();
    const Rect square{-0.4, 0.4, -0.3, 0.5, 1.0};
    addMesh(s, quad(square), glm::dmat4(1.0), 0, 1);
    Light spot;
    spot.type = LightType::Spot;
    spot.position = {2.0, 3.0, 0.2};
    spot.direction = glm::normalize(glm::dvec3(-0.5, -1.0, 0.0));
    spot.cutoff_deg = 70.0;  // the whole shadow lies well inside the cone
    spot.attenuation = {1.0, 0.0, 0.0};
    spot.shadow.casts = true;
    s.lights.push_back(spot);
    // From floor point P the ray to the light crosses the square's plane at
    // Q = P + (L - P) h / L.y: a central projection that shrinks distances by (L.y - h) / L.y.
    const double shrink = (spot.position.y - square.h) / spot.position.y;
    const Tally t = classify(s, [&](const glm::dvec3& p) {
        const glm::dvec3 q = p + (spot.position - p) * ((square.h - p.y) / (spot.position.y - p.y));
        return rectShadow(square, q, shrink);
    });
    EXPECT_EQ(t.misclassified, 0);
    EXPECT_GT(t.shadowed, 300);  // (0.8 / shrink) x (0.8 / shrink) m, about 470 pixels
    EXPECT_GT(t.lit, 10000);
}

// Acne's limit case for exact rays: light from 0 to 80 degrees off the normal shadows no
// pixel of an unoccluded floor, at the origin and 1e6 m from it (the offset grows with |p|).
TEST(ReferenceShadows, UnoccludedPlaneHasNoShadowedPixelUpTo80Degrees) {
    for (const double far : {0.0, 1e6})
        for (const double degrees : {0.0, 30.0, 60.0, 75.0, 80.0}) {
            Scene s = floorScene(glm::dvec3(far, 0.0, -far));
            const double a = degrees * std::numbers::pi / 180.0;
            s.lights.push_back(directionalShadow({std::sin(a), -std::cos(a), 0.0}));
            Light point;
            point.type = LightType::Point;
            point.position = glm::dvec3(far, 0.0, -far) + glm::dvec3(-30.0 * std::sin(a), 30.0 * std::cos(a), 1.0);
            point.shadow.casts = true;
            s.lights.push_back(point);
            ReferenceOptions options;
            options.progress = false;
            options.shadowed = true;
            auto image = renderReference(s, options);
            ASSERT_TRUE(image) << image.error().message;
            const ImageChannel* shadowed = image->find("shadowed.X");
            const ImageChannel* diffuse = image->find("diffuse.R");
            ASSERT_TRUE(shadowed && diffuse);
            int count = 0;
            for (std::size_t k = 0; k < shadowed->values.size(); ++k) {
                count += shadowed->values[k] != 0.0f;
                ASSERT_GT(diffuse->values[k], 0.0f) << "every floor pixel is lit (" << degrees << " degrees)";
            }
            EXPECT_EQ(count, 0) << degrees << " degrees, floor " << far << " m from the origin";
        }
}

TEST(ReferenceShadows, BlendedSurfaceCastsNoShadow) {
    const Rect square{-0.5, 0.5, -0.5, 0.5, 1.0};
    const Light light = directionalShadow({1.5, -1.0, 0.0});
    auto scene = [&](double opacity) {
        Scene s = floorScene();
        Material glass;
        glass.opacity = opacity;
        s.materials.push_back(glass);
        addMesh(s, quad(square), glm::dmat4(1.0), 1, 1);
        s.lights.push_back(light);
        return s;
    };
    // Opaque, the square's shadow is there (so the count below could fail) ...
    const Tally opaque = classify(scene(1.0), [&](const glm::dvec3& p) {
        return rectShadow(square, p - light.direction * (square.h / -light.direction.y), 1.0);
    });
    EXPECT_EQ(opaque.misclassified, 0);
    EXPECT_GT(opaque.shadowed, 200);
    // ... blended, no floor pixel is shadowed and the floor is lit exactly as without it.
    const Tally blended = classify(scene(0.5), [](const glm::dvec3&) { return Expected{false, 1e9}; });
    EXPECT_EQ(blended.misclassified, 0);
    EXPECT_GT(blended.lit, 10000);
}

// A blended pane receives the shadow of an opaque roof above it: the pane's pixel under the
// roof's shadow is darker than with the light unshadowed, one beside it is the same.
TEST(ReferenceShadows, BlendedSurfaceReceivesShadows) {
    auto scene = [](bool casts) {
        Scene s = floorScene();
        Material glass;
        glass.opacity = 0.5;
        s.materials.push_back(glass);
        addMesh(s, quad({-0.5, 0.5, -0.5, 0.5, 1.0}), glm::dmat4(1.0), 1, 1);
        // Its shadow on the pane (shifted 1.5 m in x per metre of drop) covers x in [-0.9, -0.1].
        addMesh(s, quad({-2.4, -1.6, -0.3, 0.3, 2.0}), glm::dmat4(1.0), 0, 2);
        Light light = directionalShadow({1.5, -1.0, 0.0});
        light.shadow.casts = casts;
        s.lights.push_back(light);
        return s;
    };
    ReferenceOptions options;
    options.progress = false;
    const Scene with = scene(true), without = scene(false);  // the renderers borrow them
    auto shadowed = ReferenceRenderer::make(with, options);
    auto unshadowed = ReferenceRenderer::make(without, options);
    ASSERT_TRUE(shadowed && unshadowed);
    // Pixel centres: (74, 44) at x = -0.31, z = -0.03 (in the roof's shadow on the pane; the
    // floor below it is lit); (85, 44) at x = 0.28 (outside it, floor lit too).
    const ReferencePixel in_shadow = shadowed->pixel(74, 44), in_light = unshadowed->pixel(74, 44);
    EXPECT_LT(in_shadow.color.r, in_light.color.r - 0.01);
    EXPECT_EQ(shadowed->pixel(85, 44).color, unshadowed->pixel(85, 44).color);
    EXPECT_EQ(in_shadow.shadowed, 0) << "the floor under the pane is lit: the channel is the opaque surface's";
}

TEST(ReferenceShadows, MaskedOccluderCastsOnlyWhereAlphaPasses) {
    Scene s = floorScene();
    Material cutout;
    cutout.alpha_mode = AlphaMode::Mask;
    cutout.alpha_cutoff = 0.5;
    s.materials.push_back(cutout);
    const Rect kept{-0.8, 0.0, -0.4, 0.4, 1.0};
    const Rect cut{0.0, 0.8, -0.4, 0.4, 1.0};
    Mesh both = quad(kept, 1.0f);
    const Mesh second = quad(cut, 0.0f);
    for (std::uint32_t index : second.indices) both.indices.push_back(index + 4);
    both.vertices.insert(both.vertices.end(), second.vertices.begin(), second.vertices.end());
    both.has_vertex_colors = true;
    addMesh(s, both, glm::dmat4(1.0), 1, 1);
    const Light light = directionalShadow({1.5, -1.0, 0.0});
    s.lights.push_back(light);
    auto towards = [&](const glm::dvec3& p) { return p - light.direction * (kept.h / -light.direction.y); };
    int cut_region = 0;
    const Tally t = classify(s, [&](const glm::dvec3& p) {
        const glm::dvec3 q = towards(p);
        if (cut.inset(q.x, q.z) > kBand) ++cut_region;  // where the cut-out half would shadow
        return rectShadow(kept, q, 1.0);
    });
    EXPECT_EQ(t.misclassified, 0);
    EXPECT_GT(t.shadowed, 100);  // 0.8 x 0.8 m: about 207 pixels, 132 of them outside the band
    EXPECT_GT(cut_region, 100) << "the cut-out half's would-be shadow is tested, and found lit";
}

// ---------------------------------------------------------------------------------------------
// The offset rule of SPEC 4.5, on a floor quad and thin films above it.

struct OffsetScene {
    Scene scene;
    reference::SceneGeometry geometry;
    std::uint32_t floor_triangle = 0;  // the BVH primitive of the floor's first triangle
};

OffsetScene offsetScene(double film_height) {
    OffsetScene o;
    o.scene.materials.push_back(Material{});
    addMesh(o.scene, quad({-1.0, 1.0, -1.0, 1.0, 0.0}), glm::dmat4(1.0), 0, 0);
    if (film_height > 0.0) addMesh(o.scene, quad({0.0, 0.2, 0.1, 0.3, film_height}), glm::dmat4(1.0), 0, 1);
    auto geometry = reference::buildSceneGeometry(o.scene);
    EXPECT_TRUE(geometry) << geometry.error().message;
    o.geometry = std::move(*geometry);
    o.geometry.scene = &o.scene;
    const auto& triangles = o.geometry.bvh.triangles();
    for (std::uint32_t k = 0; k < triangles.size(); ++k)
        if (triangles[k].instance == 0 && triangles[k].triangle == 0) o.floor_triangle = k;
    return o;
}

reference::ShadingLight pointAt(glm::dvec3 position) {
    reference::ShadingLight l;
    l.position = position;
    l.casts_shadow = true;
    return l;
}

TEST(ShadowRayOffset, IsSpecsBound) {
    const glm::dvec3 p(3.0, 0.0, 4.0);
    EXPECT_DOUBLE_EQ(reference::shadowRayOffset(p, glm::dvec3(0.0, 12.0, 0.0)), 1e-9 * (1.0 + 5.0 + 12.0));
    reference::ShadingLight sun;
    sun.direction = {0.0, -1.0, 0.0};
    const reference::ShadowRay r = reference::shadowRayTowards(sun, LightType::Directional, p);
    EXPECT_DOUBLE_EQ(r.t_min, 1e-9 * (1.0 + 5.0)) << "a directional light has no |p_L|";
    EXPECT_TRUE(std::isinf(r.t_max));
    EXPECT_EQ(r.ray.direction, glm::dvec3(0.0, 1.0, 0.0)) << "along -l";
}

TEST(ShadowRayOffset, HitsWithinTheOffsetDoNotCountBeyondItTheyDo) {
    const glm::dvec3 p(0.1, 0.0, 0.2);
    const reference::ShadingLight light = pointAt({0.1, 2.0, 0.2});
    const double offset = reference::shadowRayOffset(p, light.position);  // about 3.2e-9
    {
        const OffsetScene o = offsetScene(0.5 * offset);
        EXPECT_EQ(reference::ShadowRays(o.geometry, o.floor_triangle).visibility(light, LightType::Point, p), 1.0);
    }
    {
        const OffsetScene o = offsetScene(2.0 * offset);
        EXPECT_EQ(reference::ShadowRays(o.geometry, o.floor_triangle).visibility(light, LightType::Point, p), 0.0);
    }
    {
        const OffsetScene o = offsetScene(3.0);  // beyond the light: not between p and it
        EXPECT_EQ(reference::ShadowRays(o.geometry, o.floor_triangle).visibility(light, LightType::Point, p), 1.0);
    }
}

TEST(ShadowRayOffset, TheSurfacesOwnTriangleNeverCounts) {
    // p 1e-7 below its own triangle (far more than the offset): the ray meets that triangle at
    // t = 1e-7, which counts for no other triangle but not for its own.
    const OffsetScene o = offsetScene(0.0);
    const glm::dvec3 p(0.5, -1e-7, -0.5);
    const reference::ShadingLight light = pointAt({0.5, 2.0, -0.5});
    // The floor triangle above p (the ray straight up meets it), and the other one.
    const auto& tris = o.geometry.bvh.triangles();
    ASSERT_EQ(tris.size(), 2u);
    const reference::Ray up{p, {0.0, 1.0, 0.0}};
    const std::uint32_t holder = reference::intersectTriangle(up, tris[0], 0.0, 1.0) ? 0u : 1u;
    ASSERT_TRUE(reference::intersectTriangle(up, tris[holder], 0.0, 1.0));
    const std::uint32_t not_holder = 1u - holder;
    EXPECT_EQ(reference::ShadowRays(o.geometry, holder).visibility(light, LightType::Point, p), 1.0);
    EXPECT_EQ(reference::ShadowRays(o.geometry, not_holder).visibility(light, LightType::Point, p), 0.0);
}

TEST(ShadowRayOffset, ALightOnThePointIsVisible) {
    const OffsetScene o = offsetScene(1e-3);
    const glm::dvec3 p(0.1, 0.0, 0.2);
    EXPECT_EQ(reference::ShadowRays(o.geometry, o.floor_triangle).visibility(pointAt(p), LightType::Point, p), 1.0);
}

}  // namespace
}  // namespace gbr
