// The GL shadow maps (SPEC 4.5) against the reference's exact shadow rays, which the test
// calls in-process on the same scene: per light type (spot, point, directional), the GL
// `shadowed` channel (SPEC 7) against the reference's, outside an edge band around the
// reference's shadow boundary, also in a closed room (cube-face seams) and on the glTF Duck;
// a box's contact shadow (peter-panning); acne on an unoccluded plane lit at up to 80
// degrees; light through a 0.05 m wall; and all five strategies agreeing with shadows on.
//
// The comparison images are 160x90 seen straight down through an orthographic camera, as in
// tests/unit/test_reference_shadows.cpp: a pixel covers kFootprint metres of floor everywhere.
//
// The edge band (SPEC 4.5: 1.5 projected texels around the reference's shadow boundary). A
// map texel of width w at the receiver (w from the map's own record: its footprint factor
// times the distance along the light's view axis; the orthographic map's is constant) covers
// w / cos(theta) of a receiver lit at theta from its normal, along the tilt. A pixel P is in
// the band when some surface pixel within 1.5 w / max(cos theta, 0.05) of P (measured in
// pixels: the camera sees every surface from straight above) has the other reference class;
// there either answer is the sampling's, not the bias's. The 0.05 keeps grazing receivers
// (a sphere's terminator) inside a finite band of 30 texels.
#include "support/gl_test_support.h"
#include "support/top_down_camera.h"

#include "frame/scene_box.h"
#include "reference/reference_renderer.h"
#include "scene/scene_loader.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <optional>
#include <functional>
#include <iostream>

namespace gbr::test {
namespace {

constexpr int kWidth = 160;
constexpr int kHeight = 90;
constexpr double kHalfHeight = 2.5;
constexpr double kFootprint = 2.0 * kHalfHeight / kHeight;  // metres per pixel
// SPEC 4.5's target: misclassified pixels outside the band, of the pixels the light reaches.
constexpr double kMaxMisclassified = 0.005;

// A 24 m floor (8 x 8 quads) at y = 0 seen from 10 m straight above: image x along +x, image
// up along -z; ambient so that every surface pixel has a nonzero radiance.
Scene topDownScene(int width = kWidth, int height = kHeight) {
    Scene s = emptyScene(width, height);
    test::lookStraightDown(s.camera, glm::dvec3(0.0), kHalfHeight);
    s.ambient = {0.2, 0.2, 0.2};
    const int floor = addMaterial(s, matteMaterial({0.8, 0.8, 0.8}));
    addInstance(s, addMesh(s, PrimitiveKind::Plane, 8), glm::scale(glm::dmat4(1.0), glm::dvec3(24.0, 1.0, 24.0)),
                floor);
    return s;
}

LightShadow shadowOf(int map_size, ShadowFilter filter = ShadowFilter::Hard) {
    return LightShadow{.casts = true, .map_size = map_size, .filter = filter, .pcf_taps = 3};
}

Light directional(glm::dvec3 travel, int map_size) {
    Light l;
    l.type = LightType::Directional;
    l.direction = glm::normalize(travel);
    l.intensity = glm::dvec3(1.0);
    l.shadow = shadowOf(map_size);
    return l;
}

Light spot(glm::dvec3 position, glm::dvec3 target, double cutoff_deg, int map_size) {
    Light l;
    l.type = LightType::Spot;
    l.position = position;
    l.direction = glm::normalize(target - position);
    l.cutoff_deg = cutoff_deg;
    l.intensity = glm::dvec3(4.0);
    l.shadow = shadowOf(map_size);
    return l;
}

Light point(glm::dvec3 position, int map_size) {
    Light l;
    l.type = LightType::Point;
    l.position = position;
    l.intensity = glm::dvec3(4.0);
    l.shadow = shadowOf(map_size);
    return l;
}

// Whether light `l` reaches world point p (I_e > 0): a spot's cone; point and directional
// lights (no range, default attenuation) reach everything.
bool reaches(const Light& l, const glm::dvec3& p) {
    if (l.type != LightType::Spot) return true;
    const glm::dvec3 d = glm::normalize(p - l.position);
    return glm::dot(d, l.direction) > std::cos(glm::radians(l.cutoff_deg));
}

// The width of one map texel at p, from the map's record (frame/shadow_plan.h).
double texelWidth(const Light& l, const std::vector<glm::vec4>& records, const glm::dvec3& p) {
    const double factor = records[kShadowRecordFootprint].x;
    switch (l.type) {
        case LightType::Spot: return factor * glm::dot(p - l.position, l.direction);
        case LightType::Point: {
            const glm::dvec3 a = glm::abs(p - l.position);
            return factor * std::max({a.x, a.y, a.z});
        }
        default: return factor;
    }
}

// The direction light travels to p.
glm::dvec3 travelTo(const Light& l, const glm::dvec3& p) {
    return l.type == LightType::Directional ? l.direction : glm::normalize(p - l.position);
}

struct Measure {
    int reached = 0;        // surface pixels the light reaches
    int shadowed = 0;       // of those, shadowed in the reference
    int band = 0;           // left out: in the edge band
    int misclassified = 0;  // outside the band, GL's shadowed differs from the reference's
    int misclassified_all = 0;  // in total
    int gl_shadowed = 0;
    double ms = 0.0;
};

// Renders `scene` (one shadow-casting light) with GL and the reference and compares their
// `shadowed`, pixel by pixel.
Measure compareWithReference(const Scene& scene, LightingStrategy strategy = LightingStrategy::DeferredNaive) {
    Measure m;
    RenderOptions options;
    options.strategy = strategy;
    options.dump = true;
    const FrameResult frame = renderOrFail(scene, options);
    if (!frame.dump) return m;
    EXPECT_EQ(frame.plan.shadow_maps.maps.size(), 1u);
    if (frame.plan.shadow_maps.maps.size() != 1) return m;
    const Light& light = scene.lights[frame.plan.shadow_maps.maps[0].scene_light];
    const std::vector<glm::vec4>& records = frame.plan.shadow_maps.records;
    ReferenceOptions ref_options;
    ref_options.progress = false;
    auto reference = ReferenceRenderer::make(scene, ref_options);
    EXPECT_TRUE(reference) << reference.error().message;
    if (!reference) return m;

    const int w = scene.image.width, h = scene.image.height;
    const std::size_t n = std::size_t(w) * std::size_t(h);
    std::vector<ReferencePixel> ref(n);
    for (int j = 0; j < h; ++j)
        for (int i = 0; i < w; ++i) ref[std::size_t(j) * w + i] = reference->pixel(i, j);
    const DumpBuffers& d = *frame.dump;
    // The dump's rows and the reference's are the same image rows: the positions agree.
    for (std::size_t k = 0; k < n; k += n / 7 + 1) {
        if (ref[k].object < 0) continue;
        const glm::dvec3 gl_p(d.world_position[4 * k], d.world_position[4 * k + 1], d.world_position[4 * k + 2]);
        EXPECT_LT(glm::length(gl_p - ref[k].position), 2.0 * kFootprint) << "pixel " << k;
    }
    for (int j = 0; j < h; ++j)
        for (int i = 0; i < w; ++i) {
            const std::size_t k = std::size_t(j) * w + i;
            const ReferencePixel& r = ref[k];
            if (r.object < 0 || !reaches(light, r.position)) continue;
            ++m.reached;
            const int gl = int(std::lround(d.light_count[4 * k + 1]));
            m.shadowed += r.shadowed > 0;
            m.gl_shadowed += gl > 0;
            if ((gl > 0) == (r.shadowed > 0)) continue;
            ++m.misclassified_all;
            const double cos_theta = std::max(std::abs(glm::dot(r.normal, -travelTo(light, r.position))), 0.05);
            const double band_px = 1.5 * texelWidth(light, records, r.position) / cos_theta / kFootprint;
            const int reach = int(std::ceil(band_px));
            bool in_band = false;
            for (int dj = -reach; dj <= reach && !in_band; ++dj)
                for (int di = -reach; di <= reach && !in_band; ++di) {
                    const int x = i + di, y = j + dj;
                    if (x < 0 || y < 0 || x >= w || y >= h || di * di + dj * dj > band_px * band_px) continue;
                    const ReferencePixel& q = ref[std::size_t(y) * w + x];
                    in_band = q.object >= 0 && (q.shadowed > 0) != (r.shadowed > 0);
                }
            if (in_band) {
                ++m.band;
            } else {
                // Reported, not failed: SPEC 4.5's target is a share of the pixels.
                if (m.misclassified < 5)
                    std::cout << "  misclassified: pixel (" << i << ", " << j << ") at P = (" << r.position.x << ", " << r.position.y
                                  << ", " << r.position.z << "): GL shadowed " << gl << ", reference " << r.shadowed
                              << "\n";
                ++m.misclassified;
            }
        }
    return m;
}

void expectWithinTarget(const Measure& m, const char* what) {
    std::cout << what << ": " << m.reached << " pixels reached, " << m.shadowed << " shadowed in the reference, "
              << m.gl_shadowed << " in GL; misclassified " << m.misclassified_all << " in total, "
              << m.misclassified << " outside the band (" << 100.0 * m.misclassified / std::max(m.reached, 1)
              << " %)\n";
    EXPECT_GT(m.shadowed, 200) << what << ": the scene casts a shadow the light reaches";
    EXPECT_LE(m.misclassified, kMaxMisclassified * m.reached) << what;
}

int addMatte(Scene& s) { return addMaterial(s, matteMaterial({0.6, 0.5, 0.4})); }

TEST(ShadowMaps, DirectionalSphereOverPlaneMatchesTheReference) {
    Scene s = topDownScene();
    addInstance(s, addMesh(s, PrimitiveKind::Sphere, 96), glm::translate(glm::dmat4(1.0), {0.0, 1.0, 0.0}), addMatte(s));
    s.lights.push_back(directional({0.5, -1.0, 0.3}, 1024));
    expectWithinTarget(compareWithReference(s), "directional, sphere over plane, 1024 map");
}

TEST(ShadowMaps, SpotSquareOverPlaneMatchesTheReference) {
    Scene s = topDownScene();
    addInstance(s, addMesh(s, PrimitiveKind::Plane),
                glm::scale(glm::translate(glm::dmat4(1.0), {0.2, 1.0, -0.1}), glm::dvec3(1.0)), addMatte(s));
    s.lights.push_back(spot({0.3, 3.0, 0.2}, {0.0, 0.0, 0.0}, 40.0, 512));
    expectWithinTarget(compareWithReference(s), "spot, square over plane, 512 map");
}

TEST(ShadowMaps, PointSquareAndSphereMatchTheReferenceAcrossCubeFaces) {
    Scene s = topDownScene();
    const int matte = addMatte(s);
    addInstance(s, addMesh(s, PrimitiveKind::Plane),
                glm::scale(glm::translate(glm::dmat4(1.0), {-0.6, 1.2, 0.2}), glm::dvec3(0.8)), matte);
    // Low and to the side: its shadow falls on the floor through the cube's side faces.
    addInstance(s, addMesh(s, PrimitiveKind::Sphere, 64), glm::translate(glm::dmat4(1.0), {1.8, 0.5, -0.4}), matte);
    s.lights.push_back(point({0.0, 2.0, 0.0}, 512));
    expectWithinTarget(compareWithReference(s), "point, square and sphere over plane, 512 faces");
}

// Peter-panning (SPEC 4.5: a contact shadow starts within 2 texels of the exact one). A 0.4 m
// box rests on the floor, its +x face at x = -0.1, under a spot up and to its -x side (42
// degrees from the floor's normal at the contact); its shadow runs along +x from the contact.
// Seen from above through a narrow view (a pixel is 1.3 cm) with a 256 map (a texel about
// 2 cm at the floor, 2.7 cm along it at that tilt), so a gap of 2 texels is several pixels.
// Per row through the middle of the box, the first shadowed floor pixel beyond the box: the
// reference's lies at the contact (within a pixel), GL's within 2 projected texels of it
// (plus one pixel: the two starts are each rounded to a pixel centre).
TEST(ShadowMaps, ABoxOnAPlaneCastsItsContactShadowWithinTwoTexels) {
    constexpr double kHalf = 0.6;
    constexpr double kPixel = 2.0 * kHalf / kHeight;  // metres per pixel
    Scene s = topDownScene();
    s.camera.ortho_half_height = kHalf;
    constexpr double kEdge = -0.1;  // the box's +x face
    addInstance(s, addMesh(s, PrimitiveKind::Cube),
                glm::scale(glm::translate(glm::dmat4(1.0), {kEdge - 0.2, 0.2, 0.0}), glm::dvec3(0.4)), addMatte(s));
    s.lights.push_back(spot({-1.0, 1.0, 0.0}, {0.2, 0.0, 0.0}, 60.0, 256));
    const Light& light = s.lights[0];

    RenderOptions options;
    options.dump = true;
    const FrameResult frame = renderOrFail(s, options);
    ASSERT_TRUE(frame.dump);
    ASSERT_EQ(frame.plan.shadow_maps.maps.size(), 1u);
    ReferenceOptions ref_options;
    ref_options.progress = false;
    auto reference = ReferenceRenderer::make(s, ref_options);
    ASSERT_TRUE(reference) << reference.error().message;

    const glm::dvec3 contact(kEdge, 0.0, 0.0);
    const double cos_theta = glm::dot(glm::normalize(light.position - contact), glm::dvec3(0.0, 1.0, 0.0));
    const double texel_along_floor = texelWidth(light, frame.plan.shadow_maps.records, contact) / cos_theta;
    int rows = 0;
    double worst_gap = 0.0;
    for (int j = 0; j < kHeight; ++j) {
        double ref_start = 1e9, gl_start = 1e9;
        bool middle_row = false;
        for (int i = 0; i < kWidth; ++i) {
            const ReferencePixel r = reference->pixel(i, j);
            if (r.object != 0 || r.position.x < kEdge) continue;  // the floor beyond the box only
            if (std::abs(r.position.z) > 0.15) break;
            middle_row = true;
            const std::size_t k = std::size_t(j) * kWidth + i;
            if (r.shadowed > 0) ref_start = std::min(ref_start, r.position.x);
            if (frame.dump->light_count[4 * k + 1] > 0.5f) gl_start = std::min(gl_start, r.position.x);
        }
        if (!middle_row) continue;
        ++rows;
        EXPECT_LE(ref_start - kEdge, kPixel) << "row " << j << ": the reference's shadow starts at the contact";
        EXPECT_LE(gl_start - ref_start, 2.0 * texel_along_floor + kPixel) << "row " << j;
        worst_gap = std::max(worst_gap, gl_start - ref_start);
    }
    std::cout << "box on a plane, 256 map: " << rows << " rows, texel " << texel_along_floor * 100.0
              << " cm along the floor, contact shadow at most " << worst_gap * 100.0 << " cm ("
              << worst_gap / texel_along_floor << " texels) from the reference's\n";
    EXPECT_GT(rows, 10);
}

// Cube-face seams (SPEC 4.5: no line along a point light's cube-face edges). A closed room, a
// 6 x 4 m floor with four walls and a ceiling (single-sided and facing down, so the camera
// above sees through it, as the light below cannot), lit by a point light 1.2 m up: every
// face of its map sees geometry. The floor under the light's -Y face ends on the square
// |x - 0.2| = |z - 0.1| = 1.2 where the side faces take over; a 0.4 m cube casts a shadow
// across that edge (x = 1.4). Outside the band no pixel may differ, so a seam line (a row of
// misclassified pixels along the faces' edges, lit or shadowed) fails.
TEST(ShadowMaps, APointLightInAClosedRoomShowsNoCubeFaceSeams) {
    Scene s = topDownScene();
    const int matte = addMatte(s);
    const int plane = addMesh(s, PrimitiveKind::Plane);
    auto wall = [&](glm::dvec3 at, glm::dvec3 axis, double degrees, glm::dvec3 scale) {
        addInstance(s, plane, glm::scale(glm::rotate(glm::translate(glm::dmat4(1.0), at), glm::radians(degrees), axis), scale),
                    matte);
    };
    wall({-3.0, 1.25, 0.0}, {0.0, 0.0, 1.0}, -90.0, {2.5, 1.0, 4.0});
    wall({3.0, 1.25, 0.0}, {0.0, 0.0, 1.0}, 90.0, {2.5, 1.0, 4.0});
    wall({0.0, 1.25, -2.0}, {1.0, 0.0, 0.0}, 90.0, {6.0, 1.0, 2.5});
    wall({0.0, 1.25, 2.0}, {1.0, 0.0, 0.0}, -90.0, {6.0, 1.0, 2.5});
    wall({0.0, 2.5, 0.0}, {1.0, 0.0, 0.0}, 180.0, {6.0, 1.0, 4.0});
    addInstance(s, addMesh(s, PrimitiveKind::Cube), glm::scale(glm::translate(glm::dmat4(1.0), {1.0, 0.5, 0.0}), glm::dvec3(0.4)),
                matte);
    s.lights.push_back(point({0.2, 1.2, 0.1}, 256));
    const Measure m = compareWithReference(s);
    expectWithinTarget(m, "point light in a closed room, 256 faces");
    EXPECT_EQ(m.misclassified, 0) << "a misclassified pixel outside the band (a seam would be a line of them)";
}

// The glTF Duck (its own meshes, materials and textures) moved into the top-down floor scene,
// scaled to 1.6 m across and lifted 0.3 m; `rig` receives the lights the loader gave it (the
// default rig, framed on the Duck's own camera), or nullopt when the sample is absent.
std::optional<Scene> duckOverFloor(std::vector<Light>* rig = nullptr) {
    const std::filesystem::path path = std::filesystem::path(GBR_GLTF_SAMPLES) / "Duck/Duck.glb";
    if (!std::filesystem::exists(path)) return std::nullopt;
    auto duck = loadScene(path, {});
    EXPECT_TRUE(duck) << duck.error().message;
    if (!duck) return std::nullopt;
    if (rig) *rig = duck->lights;
    Scene s = topDownScene();
    const SceneBox box = sceneBox(*duck);
    EXPECT_FALSE(box.empty);
    if (box.empty) return std::nullopt;
    const glm::dvec3 extent = box.max - box.min;
    const double k = 1.6 / std::max({extent.x, extent.y, extent.z});
    const glm::dvec3 base(0.5 * (box.min.x + box.max.x), box.min.y, 0.5 * (box.min.z + box.max.z));
    const glm::dmat4 place = glm::scale(glm::translate(glm::dmat4(1.0), {0.0, 0.3, 0.0}), glm::dvec3(k)) *
                             glm::translate(glm::dmat4(1.0), -base);
    const int first_material = int(s.materials.size());
    const int first_mesh = int(s.meshes.size());
    for (const Material& m : duck->materials) s.materials.push_back(m);
    for (Mesh mesh : duck->meshes) {
        if (mesh.material >= 0) mesh.material += first_material;
        s.meshes.push_back(std::move(mesh));
    }
    s.textures = duck->textures;  // the floor scene has none: the materials' indices hold
    for (Instance i : duck->instances) {
        i.mesh += first_mesh;
        i.transform = place * i.transform;
        if (i.material_override >= 0) i.material_override += first_material;
        i.object = int(s.instances.size());
        s.instances.push_back(i);
    }
    return s;
}

// A real model: the glTF Duck over the floor, lit by a shadowed spot (512 map) from above and
// to the side: the duck shadows itself (its far side, the neck under the head) and the floor. The
// band is computed as for the other scenes, from the receiver's own texel and tilt; on the
// duck's curved surface, seen from above, a world distance spans fewer pixels than on the
// floor, so there the band is a little wider than 1.5 texels (never narrower).
TEST(ShadowMaps, TheGltfDuckUnderAShadowedSpotMatchesTheReference) {
    auto s = duckOverFloor();
    if (!s) GTEST_SKIP() << "glTF sample Duck/Duck.glb not found in " GBR_GLTF_SAMPLES;
    s->lights.push_back(spot({-1.2, 3.0, 0.8}, {0.2, 0.0, -0.2}, 40.0, 512));
    expectWithinTarget(compareWithReference(*s), "spot over the glTF Duck, 512 map");
}

// SPEC 4.5: the default rig's key light casts a shadow. The rig as the loader made it for the
// Duck (key, fill and rim, directional, from the Duck's framing camera; only the key casts,
// with the map's defaults: 2048, hard), over the Duck on the floor: the key light's shadow
// (the one map) against the reference's rays, as for every other light here.
TEST(ShadowMaps, TheDefaultRigsKeyLightShadowsTheGltfDuckAsTheReferenceDoes) {
    std::vector<Light> rig;
    auto s = duckOverFloor(&rig);
    if (!s) GTEST_SKIP() << "glTF sample Duck/Duck.glb not found in " GBR_GLTF_SAMPLES;
    ASSERT_EQ(rig.size(), 3u);
    EXPECT_TRUE(rig[0].shadow.casts) << "the key light casts";
    EXPECT_FALSE(rig[1].shadow.casts || rig[2].shadow.casts) << "fill and rim do not";
    s->lights = rig;
    expectWithinTarget(compareWithReference(*s), "the default rig over the glTF Duck (key light, 2048 map)");
}

// SPEC 4.5: an unoccluded plane lit at up to 80 degrees from its normal shows no shadowed
// pixel, for every light type (the floor's only occluder would be itself).
TEST(ShadowMaps, AnUnoccludedPlaneHasNoAcneUpTo80Degrees) {
    for (double deg : {0.0, 30.0, 60.0, 75.0, 80.0}) {
        const double a = glm::radians(deg);
        const glm::dvec3 towards_light(std::sin(a), std::cos(a), 0.0);
        for (LightType type : {LightType::Directional, LightType::Spot, LightType::Point}) {
            Scene s = topDownScene();
            if (type == LightType::Directional) s.lights.push_back(directional(-towards_light, 512));
            if (type == LightType::Spot) s.lights.push_back(spot(4.0 * towards_light, {0.0, 0.0, 0.0}, 25.0, 512));
            if (type == LightType::Point) s.lights.push_back(point(3.0 * towards_light, 256));
            RenderOptions options;
            options.dump = true;
            const FrameResult frame = renderOrFail(s, options);
            ASSERT_TRUE(frame.dump);
            int shadowed = 0, lit = 0;
            const std::size_t n = std::size_t(kWidth) * kHeight;
            for (std::size_t k = 0; k < n; ++k) {
                if (frame.dump->albedo[4 * k + 3] == 0.0f) continue;
                shadowed += frame.dump->light_count[4 * k + 1] != 0.0f;
                lit += frame.dump->diffuse[4 * k] > 0.0f;
            }
            EXPECT_EQ(shadowed, 0) << lightKind(type).name << " at " << deg << " degrees";
            EXPECT_GT(lit, 500) << lightKind(type).name << " at " << deg << " degrees lights the floor";
        }
    }
}

// A slab 0.05 m thick between a spot and the floor: no light reaches the floor under it
// (outside the band), and the slab's own top is lit.
TEST(ShadowMaps, AThinWallLetsNoLightThrough) {
    Scene s = topDownScene();
    addInstance(s, addMesh(s, PrimitiveKind::Cube),
                glm::scale(glm::translate(glm::dmat4(1.0), {0.0, 1.0, 0.0}), glm::dvec3(3.0, 0.05, 1.6)), addMatte(s));
    s.lights.push_back(spot({0.0, 3.0, 0.0}, {0.0, 0.0, 0.0}, 40.0, 256));
    const Measure m = compareWithReference(s);
    expectWithinTarget(m, "spot over a 0.05 m slab, 256 map");
    // The floor under the slab: |x| < 1.5 * 3 / 1.975 and |z| < 0.8 * 3 / 1.975 (the central
    // projection from the light through the slab's underside), less the band.
    RenderOptions options;
    options.dump = true;
    const FrameResult frame = renderOrFail(s, options);
    ASSERT_TRUE(frame.dump);
    const double scale = 3.0 / (3.0 - 0.975);
    const double band = 1.5 * 2.0 * std::tan(glm::radians(40.0)) * 3.0 / 256.0 + 2.0 * kFootprint;
    int under = 0, leaked = 0;
    for (int j = 0; j < kHeight; ++j)
        for (int i = 0; i < kWidth; ++i) {
            const std::size_t k = std::size_t(j) * kWidth + i;
            const glm::dvec3 p(frame.dump->world_position[4 * k], frame.dump->world_position[4 * k + 1],
                               frame.dump->world_position[4 * k + 2]);
            if (p.y > 0.5 || std::abs(p.x) > 1.5 * scale - band || std::abs(p.z) > 0.8 * scale - band) continue;
            if (!reaches(s.lights[0], p)) continue;
            ++under;
            leaked += frame.dump->diffuse[4 * k] != 0.0f;
        }
    EXPECT_GT(under, 1000);
    EXPECT_EQ(leaked, 0) << "floor pixels under the slab lit";
}

// Every strategy shades through the one lookup with the same maps: the radiance agrees with
// deferred-naive's to 1e-5 of the peak (float rounding of the different loops' sums), with a
// spot, a point and a directional light casting shadows, and a transparent pane receiving them.
// A sphere, a box, a floor and a transparent pane under a shadowed directional light, spot
// and point light.
Scene strategiesScene() {
    Scene s = emptyScene(160, 90);
    lookAt(s, {3.0, 4.0, 6.0}, {0.0, 0.3, 0.0});
    s.ambient = {0.05, 0.05, 0.05};
    const int matte = addMatte(s);
    Material shiny = matteMaterial({0.3, 0.6, 0.9});
    shiny.k_specular = 0.5;
    shiny.shininess = 40.0;
    const int shiny_material = addMaterial(s, shiny);
    Material glass = matteMaterial({0.9, 0.9, 0.9});
    glass.alpha_mode = AlphaMode::Blend;
    glass.opacity = 0.4;
    glass.double_sided = true;
    const int glass_material = addMaterial(s, glass);
    addInstance(s, addMesh(s, PrimitiveKind::Plane, 4), glm::scale(glm::dmat4(1.0), glm::dvec3(8.0, 1.0, 8.0)), matte);
    addInstance(s, addMesh(s, PrimitiveKind::Sphere, 48), glm::translate(glm::dmat4(1.0), {0.0, 0.8, 0.0}),
                shiny_material);
    addInstance(s, addMesh(s, PrimitiveKind::Cube),
                glm::scale(glm::translate(glm::dmat4(1.0), {-1.2, 0.4, 0.8}), glm::dvec3(0.8)), matte);
    addInstance(s, addMesh(s, PrimitiveKind::Plane),
                glm::scale(glm::translate(glm::dmat4(1.0), {1.2, 0.6, 1.0}), glm::dvec3(1.0)), glass_material);
    s.lights.push_back(directional({0.4, -1.0, -0.3}, 512));
    s.lights.push_back(spot({-1.5, 3.0, 2.0}, {0.0, 0.0, 0.0}, 35.0, 512));
    Light lamp = point({1.5, 2.0, -1.0}, 256);
    lamp.range = 6.0;
    s.lights.push_back(lamp);
    return s;
}

// Every strategy against deferred-naive with the same maps, to 1e-5 of the peak radiance
// (float rounding of the same sums in another order, as without shadows).
void expectStrategiesAgree(const Scene& s) {
    RenderOptions options;
    options.strategy = LightingStrategy::DeferredNaive;
    options.dump = true;
    const FrameResult base = renderOrFail(s, options);
    ASSERT_TRUE(base.dump);
    int shadowed = 0;
    for (std::size_t k = 0; k < base.dump->light_count.size(); k += 4) shadowed += base.dump->light_count[k + 1] > 0.0f;
    EXPECT_GT(shadowed, 500) << "the scene has shadows";
    float peak = 0.0f;
    for (float v : base.radiance.pixels) peak = std::max(peak, v);
    for (LightingStrategy strategy : kStrategies) {
        if (strategy == LightingStrategy::DeferredNaive) continue;
        RenderOptions o;
        o.strategy = strategy;
        const FrameResult f = renderOrFail(s, o);
        ASSERT_EQ(f.radiance.pixels.size(), base.radiance.pixels.size());
        EXPECT_TRUE(f.plan.runs("shadow-maps")) << strategyName(strategy);
        float worst = 0.0f;
        for (std::size_t i = 0; i < f.radiance.pixels.size(); ++i)
            worst = std::max(worst, std::abs(f.radiance.pixels[i] - base.radiance.pixels[i]));
        EXPECT_LE(worst, 1e-5f * peak) << strategyName(strategy);
    }
}

TEST(ShadowMaps, AllStrategiesAgreeWithShadowsOn) {
    const Scene s = strategiesScene();
    const FrameResult f = renderOrFail(s);
    EXPECT_FALSE(f.plan.features.unshadowed) << "every light casts: one loop per kind";
    expectStrategiesAgree(s);
}

// Lights that cast nothing beside casting ones of every kind, listed before them: the light
// list puts each kind's casting lights first, forward and deferred-naive loop over the two
// ranges apart (the second without the lookup), while tiled, clustered and volumes test each
// light's map index. Both must give the same image.
TEST(ShadowMaps, AllStrategiesAgreeWithLightsThatCastNoneBesideCastingOnes) {
    Scene s = strategiesScene();
    std::vector<Light> plain = {directional({-0.5, -1.0, 0.2}, 512), spot({1.5, 3.0, 1.5}, {0.0, 0.0, 0.0}, 30.0, 512),
                                point({-1.0, 1.5, -1.5}, 256)};
    for (Light& l : plain) {
        l.shadow.casts = false;
        l.intensity *= 0.5;
    }
    s.lights.insert(s.lights.begin(), plain.begin(), plain.end());
    const FrameResult f = renderOrFail(s);
    EXPECT_TRUE(f.plan.features.unshadowed);
    EXPECT_EQ(f.plan.shadow_maps.maps.size(), 3u);
    for (std::size_t k = 0; k < kLightKindCount; ++k)
        EXPECT_EQ(f.plan.lights.casting_ends[k], (k == 0 ? 0u : f.plan.lights.ends[k - 1]) + 1u) << "kind " << k;
    for (const ShadowMap& m : f.plan.shadow_maps.maps) EXPECT_GE(m.scene_light, 3u) << "only the casting lights";
    expectStrategiesAgree(s);
}

// The maps persist across frames: a steady frame, or one whose camera moved, draws no map (a
// map is a view of the world from its light); moving one light redraws its map alone, and the
// cached texels give the image a fresh render of the moved scene gives, bit for bit.
TEST(ShadowMaps, ASteadyFrameRerendersNoMapAndAMovedLightOnlyItsOwn) {
    Scene s = topDownScene();
    addInstance(s, addMesh(s, PrimitiveKind::Plane),
                glm::scale(glm::translate(glm::dmat4(1.0), {0.2, 1.0, -0.1}), glm::dvec3(1.0)), addMatte(s));
    s.lights.push_back(spot({0.3, 3.0, 0.2}, {0.0, 0.0, 0.0}, 40.0, 256));
    s.lights.push_back(point({-1.0, 2.0, 0.0}, 128));
    Renderer& renderer = sharedRenderer();
    ASSERT_TRUE(renderer.setScene(s));
    FrameInput input = frameInputOf(s);
    auto frame = [&] {
        auto f = renderer.renderFrame(input, {});
        EXPECT_TRUE(f) << f.error().message;
        return f ? std::move(*f) : FrameResult{};
    };
    const FrameResult first = frame();
    EXPECT_EQ(first.shadows.maps_rendered, 2u);
    EXPECT_EQ(first.shadows.layers_rendered, 7u) << "a spot's view and a point light's six faces";
    const FrameResult steady = frame();
    EXPECT_EQ(steady.shadows.maps_rendered, 0u);
    EXPECT_EQ(steady.radiance.pixels, first.radiance.pixels);
    input.camera.position.x += 0.5;
    EXPECT_EQ(frame().shadows.maps_rendered, 0u) << "the camera moved: the maps did not change";
    input.camera = s.camera;

    Scene moved = s;
    moved.lights[0].position.x += 0.4;
    input.lights = moved.lights;
    const FrameResult after = frame();
    EXPECT_EQ(after.shadows.maps_rendered, 1u);
    EXPECT_EQ(after.shadows.layers_rendered, 1u) << "only the spot's map";
    const FrameResult fresh = renderOrFail(moved, {});
    EXPECT_EQ(fresh.shadows.maps_rendered, 2u) << "a new scene draws every map";
    EXPECT_NE(after.radiance.pixels, first.radiance.pixels) << "the shadow moved";
    EXPECT_EQ(after.radiance.pixels, fresh.radiance.pixels);
}

// Without a shadow-casting light the pass is skipped with its reason and no map is made.
TEST(ShadowMaps, TheShadowPassIsSkippedWithoutCasters) {
    Scene s = topDownScene();
    Light l = directional({0.0, -1.0, 0.0}, 512);
    l.shadow.casts = false;
    s.lights.push_back(l);
    const FrameResult f = renderOrFail(s, {});
    EXPECT_FALSE(f.plan.runs("shadow-maps"));
    EXPECT_FALSE(f.plan.features.shadows);
    EXPECT_TRUE(f.plan.shadow_maps.empty());
}

}  // namespace
}  // namespace gbr::test
