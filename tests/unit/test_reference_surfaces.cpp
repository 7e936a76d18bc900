// The reference renderer's visibility rules against hand-derived expectations: which surface a
// pixel sees (culling, alpha masks, near/far), how transparent surfaces composite, the id
// channels, the camera and texture conventions shared with the GL renderer, and the output
// image's layout. Shading values are computed here from SPEC 4 directly; tolerance 1e-12
// relative (double arithmetic, a few dozen operations).
#include "reference/camera_rays.h"
#include "reference/reference_renderer.h"
#include "reference/texture_sampling.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

using namespace gbr;
using gbr::reference::CameraRays;

namespace {

constexpr double kRel = 1e-12;
const double kDeg = std::numbers::pi / 180.0;
const glm::dvec3 kBackground{0.01, 0.02, 0.03};
const glm::dvec3 kIntensity{1.0, 0.8, 0.6};
const double kTheta = 37.0 * kDeg;  // angle of the directional light from straight down

// Lit by one directional light at kTheta, seen from straight above (v = +y): the closed
// form of SPEC 4.2 for a surface with normal +y.
glm::dvec3 litFromAbove(const Material& m, const glm::dvec3& c_dif,
                        const glm::dvec3& ambient = glm::dvec3(0.0)) {
    return ambient * m.k_ambient * c_dif + kIntensity * m.k_diffuse * c_dif * std::cos(kTheta) +
           kIntensity * m.k_specular * m.specular_color *
               std::pow(std::cos(kTheta), m.shininess);
}

Material material(const glm::dvec3& color) {
    Material m;
    m.color = color;
    m.specular_color = {1.0, 0.9, 0.8};
    return m;
}

// An axis-aligned quad at height y over [x0, x1] x [z0, z1], CCW seen from above (normal +y),
// or from below when `down`.
Mesh quadMesh(double y, double x0, double x1, double z0, double z1, int material_index,
              bool down = false) {
    Mesh q;
    q.name = "quad";
    const glm::vec3 n(0.0f, down ? -1.0f : 1.0f, 0.0f);
    for (glm::dvec3 p : {glm::dvec3(x0, y, z0), glm::dvec3(x1, y, z0), glm::dvec3(x1, y, z1),
                         glm::dvec3(x0, y, z1)})
        q.vertices.push_back(Vertex{.position = glm::vec3(p), .normal = n});
    q.indices = down ? std::vector<std::uint32_t>{0, 1, 2, 0, 2, 3}
                     : std::vector<std::uint32_t>{0, 2, 1, 0, 3, 2};
    q.material = material_index;
    return q;
}

// 9x9 orthographic view straight down at the origin; the centre pixel (4, 4) hits (0, y, 0).
Scene emptyScene() {
    Scene s;
    s.image.width = 9;
    s.image.height = 9;
    s.image.background = kBackground;
    s.camera.projection = Projection::Orthographic;
    s.camera.position = {0.0, 5.0, 0.0};
    s.camera.forward = {0.0, -1.0, 0.0};
    s.camera.up = {0.0, 0.0, -1.0};
    s.camera.ortho_half_height = 1.0;
    s.camera.near = 0.1;
    s.camera.far = 100.0;
    Light l;
    l.type = LightType::Directional;
    l.direction = {std::sin(kTheta), -std::cos(kTheta), 0.0};
    l.intensity = kIntensity;
    s.lights.push_back(l);
    s.materials.push_back(material({0.8, 0.8, 0.8}));  // the default, as loaders make it
    return s;
}

// Adds a quad (its own mesh, material and instance) and returns the material index.
int addQuad(Scene& s, const Material& m, double y, int object, bool down = false,
            double half = 8.0) {
    s.materials.push_back(m);
    const int mat = int(s.materials.size()) - 1;
    // Offset so the diagonal misses the centre pixel.
    s.meshes.push_back(quadMesh(y, -half * 0.5, half * 1.5, -half, half, mat, down));
    s.instances.push_back(Instance{.mesh = int(s.meshes.size()) - 1, .object = object});
    return mat;
}

ReferencePixel centre(const Scene& scene) {
    auto renderer = ReferenceRenderer::make(scene, ReferenceOptions{.progress = false});
    EXPECT_TRUE(renderer) << renderer.error().message;
    return renderer->pixel(4, 4);
}

void expectRel(const glm::dvec3& got, const glm::dvec3& expected, const char* what) {
    for (int c = 0; c < 3; ++c)
        EXPECT_NEAR(got[c], expected[c], kRel * std::max(std::abs(expected[c]), 1e-300))
            << what << " channel " << c;
}

void expectBackground(const ReferencePixel& p) {
    expectRel(p.color, kBackground, "background");
    EXPECT_EQ(p.alpha, 0.0);
    EXPECT_EQ(p.object, -1);
    EXPECT_EQ(p.primitive, -1);
}

const ImageChannel& channel(const ChannelImage& image, const std::string& name) {
    for (const ImageChannel& c : image.channels)
        if (c.name == name) return c;
    ADD_FAILURE() << "no channel " << name;
    static const ImageChannel none;
    return none;
}

}  // namespace

TEST(ReferenceSurfaces, EmptySceneIsBackground) {
    expectBackground(centre(emptyScene()));
}

TEST(ReferenceSurfaces, SingleSidedBackFacesAreCulled) {
    Scene s = emptyScene();
    const Material m = material({0.5, 0.6, 0.7});
    addQuad(s, m, 0.0, 1, /*down=*/true);
    expectBackground(centre(s));
    // Through the culled back face the ray goes on to the plane below it.
    addQuad(s, material({0.2, 0.3, 0.4}), -1.0, 2);
    const ReferencePixel p = centre(s);
    EXPECT_EQ(p.object, 2);
    expectRel(p.color, litFromAbove(s.materials.back(), {0.2, 0.3, 0.4}), "plane below");
}

TEST(ReferenceSurfaces, DoubleSidedBackFacesAreHitAndFlipped) {
    Scene s = emptyScene();
    Material m = material({0.5, 0.6, 0.7});
    m.double_sided = true;
    addQuad(s, m, 0.0, 1, /*down=*/true);
    const ReferencePixel p = centre(s);
    EXPECT_EQ(p.object, 1);
    // Normal -y flipped to +y: lit as if it faced up.
    expectRel(p.color, litFromAbove(m, m.color), "flipped");
}

TEST(ReferenceSurfaces, MirroringTransformKeepsFrontFaces) {
    Scene s = emptyScene();
    const Material m = material({0.5, 0.6, 0.7});
    addQuad(s, m, 0.0, 1);
    // Mirror in x (det < 0): the winding seen from above flips, the facing rule's sign(det)
    // flips it back, and the inverse-transpose keeps the normal +y.
    s.instances[0].transform = glm::dmat4(glm::dvec4(-1, 0, 0, 0), glm::dvec4(0, 1, 0, 0),
                                          glm::dvec4(0, 0, 1, 0), glm::dvec4(0, 0, 0, 1));
    const ReferencePixel p = centre(s);
    EXPECT_EQ(p.object, 1);
    expectRel(p.color, litFromAbove(m, m.color), "mirrored");
}

TEST(ReferenceSurfaces, ScaledInstanceNormalsUseTheInverseTranspose) {
    Scene s = emptyScene();
    const Material m = material({0.5, 0.6, 0.7});
    addQuad(s, m, 0.0, 1);
    // A tilted quad (normal n0 = normalize(1, 2, 0) in mesh space) scaled by 3 in x: the world
    // normal is normalize(S^-T n0) = normalize(1/3, 2, 0).
    Mesh& q = s.meshes[0];
    for (Vertex& v : q.vertices) {
        v.position.y = -v.position.x * 0.5f;
        v.normal = glm::normalize(glm::vec3(1.0f, 2.0f, 0.0f));
    }
    s.instances[0].transform = glm::dmat4(glm::dvec4(3, 0, 0, 0), glm::dvec4(0, 1, 0, 0),
                                          glm::dvec4(0, 0, 1, 0), glm::dvec4(0, 0, 0, 1));
    s.lights[0].direction = {0.0, -1.0, 0.0};
    s.materials.back().k_specular = 0.0;
    const glm::dvec3 n0 = glm::dvec3(glm::normalize(glm::vec3(1.0f, 2.0f, 0.0f)));
    const glm::dvec3 n = glm::normalize(glm::dvec3(n0.x / 3.0, n0.y, n0.z));
    const ReferencePixel p = centre(s);
    expectRel(p.diffuse, kIntensity * 0.6 * m.color * n.y, "diffuse");
}

TEST(ReferenceSurfaces, AlphaMaskFromVertexAndTextureAlpha) {
    for (float alpha : {0.3f, 0.5f, 0.7f}) {
        Scene s = emptyScene();
        Material m = material({0.5, 0.6, 0.7});
        m.alpha_mode = AlphaMode::Mask;
        m.alpha_cutoff = 0.5;
        addQuad(s, m, 0.0, 1);
        addQuad(s, material({0.2, 0.3, 0.4}), -1.0, 2);
        s.meshes[0].has_vertex_colors = true;
        for (Vertex& v : s.meshes[0].vertices) v.color = {0.5f, 1.0f, 0.25f, alpha};
        const ReferencePixel p = centre(s);
        SCOPED_TRACE(alpha);
        if (alpha < 0.5f) {
            EXPECT_EQ(p.object, 2);  // discarded: alpha < cutoff
        } else {
            EXPECT_EQ(p.object, 1);  // kept, opaque: alpha is not coverage for Mask
            EXPECT_EQ(p.alpha, 1.0);
            expectRel(p.color, litFromAbove(m, m.color * glm::dvec3(0.5, 1.0, 0.25)), "kept");
        }
    }
    // The same from a 1x1 texture whose alpha 64/255 < 0.5.
    Scene s = emptyScene();
    Material m = material({0.5, 0.6, 0.7});
    m.alpha_mode = AlphaMode::Mask;
    m.base_texture.texture = 0;
    addQuad(s, m, 0.0, 1);
    s.textures.push_back(Texture{.name = "mask", .width = 1, .height = 1,
                                 .rgba8 = {255, 255, 255, 64}});
    expectBackground(centre(s));
    s.textures[0].rgba8[3] = 192;
    EXPECT_EQ(centre(s).object, 1);
}

TEST(ReferenceSurfaces, TransparentQuadOverLitPlane) {
    Scene s = emptyScene();
    s.ambient = {0.1, 0.1, 0.1};
    const Material plane = material({0.2, 0.3, 0.4});
    addQuad(s, plane, 0.0, 1);
    Material glass = material({0.9, 0.5, 0.1});
    glass.opacity = 0.4;  // transparent(): opacity < 1
    addQuad(s, glass, 1.0, 2);
    const ReferencePixel p = centre(s);
    const glm::dvec3 behind = litFromAbove(plane, plane.color, s.ambient);
    const glm::dvec3 front = litFromAbove(glass, glass.color, s.ambient);
    expectRel(p.color, 0.4 * front + 0.6 * behind, "over");
    EXPECT_EQ(p.alpha, 1.0);
    // Terms and ids belong to the opaque surface only.
    EXPECT_EQ(p.object, 1);
    expectRel(p.ambient + p.diffuse + p.specular + p.emission, behind, "opaque terms");
}

TEST(ReferenceSurfaces, TransparentLayersOverBackground) {
    Scene s = emptyScene();
    Material a = material({0.9, 0.5, 0.1});
    a.alpha_mode = AlphaMode::Blend;  // opacity 1 but Blend: coverage from vertex alpha
    Material b = material({0.1, 0.4, 0.9});
    b.opacity = 0.5;
    addQuad(s, a, 1.0, 1);  // farther from the camera
    addQuad(s, b, 2.0, 2);  // nearer
    s.meshes[0].has_vertex_colors = true;
    for (Vertex& v : s.meshes[0].vertices) v.color = {1.0f, 1.0f, 1.0f, 0.25f};
    const ReferencePixel p = centre(s);
    const glm::dvec3 ca = litFromAbove(a, a.color), cb = litFromAbove(b, b.color);
    expectRel(p.color, 0.5 * cb + 0.5 * (0.25 * ca + 0.75 * kBackground), "back to front");
    EXPECT_NEAR(p.alpha, 1.0 - 0.75 * 0.5, kRel);
    EXPECT_EQ(p.object, -1);
    expectRel(p.ambient + p.diffuse + p.specular + p.emission, glm::dvec3(0.0), "no terms");
}

TEST(ReferenceSurfaces, TransparentSurfacesBehindTheOpaqueOneAreHidden) {
    Scene s = emptyScene();
    const Material plane = material({0.2, 0.3, 0.4});
    addQuad(s, plane, 0.0, 1);
    Material glass = material({0.9, 0.5, 0.1});
    glass.opacity = 0.4;
    addQuad(s, glass, -1.0, 2);           // below the plane
    addQuad(s, glass, 1.0, 3, true);      // above, but its back faces the camera: culled
    expectRel(centre(s).color, litFromAbove(plane, plane.color), "only the plane");
}

TEST(ReferenceSurfaces, TransparentQuadSeenThroughItsDiagonalCountsOnce) {
    // A centred quad puts the shared diagonal through pixel centres (i == j); both triangles
    // may report the hit, but the surface is composited once.
    Scene s = emptyScene();
    Material glass = material({0.9, 0.5, 0.1});
    glass.opacity = 0.5;
    s.materials.push_back(glass);
    s.meshes.push_back(quadMesh(0.0, -2.0, 2.0, -2.0, 2.0, 1));
    s.instances.push_back(Instance{.mesh = 0, .object = 1});
    auto renderer = ReferenceRenderer::make(s, ReferenceOptions{.progress = false});
    ASSERT_TRUE(renderer);
    const glm::dvec3 expected = 0.5 * litFromAbove(glass, glass.color) + 0.5 * kBackground;
    for (int k = 0; k < 9; ++k) {
        const ReferencePixel p = renderer->pixel(k, k);
        SCOPED_TRACE(k);
        EXPECT_NEAR(p.alpha, 0.5, kRel);
        expectRel(p.color, expected, "diagonal");
    }
}

// Coplanar hits (issue 23 item 12): a glass box resting on a floor, a decal in it. The
// surfaces meet each ray at one distance up to the last bits of t, which differ pixel by
// pixel; before the tie rule the reference took whichever rounded nearer (salt-and-pepper
// speckles under toon-glass.json's cube). Now hits within bvh.h's tieWindow are one
// distance: the lower instance wins among opaque ones, and a transparent surface tied with
// the opaque one (within position precision, 1e-6 (1 + t)) is behind it, at every pixel.
// Surfaces 1e-4 apart (outside both windows: ~7e-6 and ~7e-9 here) are ordered by distance.
TEST(ReferenceSurfaces, CoplanarHitsResolveTheSameWayAtEveryPixel) {
    auto sceneWith = [](double opaque_lift, double glass_lift, bool decals) {
        Scene s = emptyScene();
        s.image.width = 64;
        s.image.height = 48;
        s.camera.projection = Projection::Perspective;
        s.camera.position = {0.3, 2.2, 6.5};
        s.camera.forward = glm::normalize(glm::dvec3(-0.3, -2.2, -6.5));
        s.camera.up = {0.0, 1.0, 0.0};
        s.camera.fov_y_deg = 30.0;
        s.materials.push_back(material({0.2, 0.6, 0.3}));  // 1: floor
        s.materials.push_back(material({0.9, 0.2, 0.1}));  // 2: an opaque decal
        Material glass = material({0.7, 0.9, 1.0});
        glass.opacity = 0.35;
        glass.double_sided = true;
        s.materials.push_back(glass);  // 3
        s.meshes.push_back(quadMesh(0.0, -6.0, 6.0, -6.0, 6.0, 1));
        s.instances.push_back(Instance{.mesh = 0, .object = 0});
        if (decals) {
            s.meshes.push_back(quadMesh(opaque_lift, -1.3, 0.1, -0.9, 1.1, 2));
            s.instances.push_back(Instance{.mesh = 1, .object = 1});
            s.meshes.push_back(quadMesh(glass_lift, 0.2, 1.7, -0.7, 1.3, 3, true));
            s.instances.push_back(Instance{.mesh = 2, .object = 2});
        }
        return s;
    };
    const auto floor_only = renderReference(sceneWith(0.0, 0.0, false), {.progress = false, .terms = false});
    const auto tied = renderReference(sceneWith(0.0, 0.0, true), {.progress = false, .terms = false});
    const auto apart = renderReference(sceneWith(1e-4, 1e-4, true), {.progress = false, .terms = false});
    ASSERT_TRUE(floor_only && tied && apart);
    const auto& object_floor = channel(*floor_only, "object.X").values;
    const auto& object_tied = channel(*tied, "object.X").values;
    const auto& object_apart = channel(*apart, "object.X").values;
    std::size_t speckles = 0, decal_pixels = 0, glass_pixels = 0;
    for (std::size_t p = 0; p < object_tied.size(); ++p) {
        // Tied: the floor (instance 0) wins everywhere, and the glass adds nothing.
        bool same = object_tied[p] == object_floor[p];
        for (int c = 0; c < 4; ++c) same = same && tied->channels[c].values[p] == floor_only->channels[c].values[p];
        speckles += !same;
        // 1e-4 above the floor: the decal and the glass are seen wherever they are.
        decal_pixels += object_apart[p] == 1.0f;
        glass_pixels += object_apart[p] == 0.0f && apart->channels[0].values[p] != floor_only->channels[0].values[p];
    }
    EXPECT_EQ(speckles, 0u) << "pixels where a tied decal or glass showed through the floor";
    EXPECT_GT(decal_pixels, 100u);
    EXPECT_GT(glass_pixels, 100u);
}

TEST(ReferenceSurfaces, NearAndFarClip) {
    Scene s = emptyScene();
    addQuad(s, material({0.5, 0.5, 0.5}), 0.0, 1);  // depth 5
    s.camera.far = 4.0;
    expectBackground(centre(s));
    s.camera.far = std::numeric_limits<double>::infinity();
    EXPECT_EQ(centre(s).object, 1);
    s.camera.near = 6.0;
    expectBackground(centre(s));
}

TEST(ReferenceSurfaces, ObjectAndPrimitiveChannels) {
    Scene s = emptyScene();
    s.image.width = 4;
    s.image.height = 2;
    s.camera.ortho_half_height = 1.0;  // the view spans x in [-2, 2], z in [-1, 1]
    s.materials.push_back(material({0.5, 0.5, 0.5}));
    // Left half: object 7, a quad over x in [-2, 0] split along its diagonal; the right half
    // is empty. Camera up is -z, so row 0 is at z = -0.5 and column 0 at x = -1.5.
    s.meshes.push_back(quadMesh(0.0, -2.0, 0.0, -1.0, 1.0, 1));
    s.instances.push_back(Instance{.mesh = 0, .object = 7});
    auto image = renderReference(s, ReferenceOptions{.threads = 3, .progress = false});
    ASSERT_TRUE(image) << image.error().message;
    const auto& object = channel(*image, "object.X").values;
    const auto& primitive = channel(*image, "primitive.X").values;
    // Triangle 0 = (x0,z0),(x1,z1),(x1,z0) holds the points with z + 1 < x + 2, triangle 1
    // those with z + 1 > x + 2; pixels (0, 0) and (1, 1) lie on the diagonal and may be either.
    EXPECT_EQ(object[0 * 4 + 1], 7.0f);  // (-0.5, -0.5): z + 1 = 0.5 < x + 2 = 1.5 -> tri 0
    EXPECT_EQ(primitive[0 * 4 + 1], 0.0f);
    EXPECT_EQ(object[1 * 4 + 0], 7.0f);  // (-1.5, 0.5): z + 1 = 1.5 > x + 2 = 0.5 -> tri 1
    EXPECT_EQ(primitive[1 * 4 + 0], 1.0f);
    for (int j = 0; j < 2; ++j)
        for (int i = 2; i < 4; ++i) {
            EXPECT_EQ(object[j * 4 + i], -1.0f);
            EXPECT_EQ(primitive[j * 4 + i], -1.0f);
        }
}

TEST(ReferenceSurfaces, ImageChannelsAndLayout) {
    Scene s = emptyScene();
    addQuad(s, material({0.5, 0.6, 0.7}), 0.0, 1);
    s.image.width = 5;
    s.image.height = 3;
    auto full = renderReference(s, ReferenceOptions{.threads = 1, .progress = false});
    ASSERT_TRUE(full) << full.error().message;
    EXPECT_EQ(full->width, 5);
    EXPECT_EQ(full->height, 3);
    std::vector<std::string> names;
    for (const ImageChannel& c : full->channels) {
        names.push_back(c.name);
        EXPECT_EQ(c.values.size(), 15u) << c.name;
    }
    const std::vector<std::string> expected{
        "R", "G", "B", "A", "ambient.R", "ambient.G", "ambient.B", "diffuse.R", "diffuse.G",
        "diffuse.B", "specular.R", "specular.G", "specular.B", "emission.R", "emission.G",
        "emission.B", "object.X", "primitive.X"};
    EXPECT_EQ(names, expected);
    EXPECT_EQ(full->string_attributes.at("gbr.renderer"), "reference");

    auto bare = renderReference(s, ReferenceOptions{.progress = false, .terms = false,
                                                    .ids = false});
    ASSERT_TRUE(bare);
    ASSERT_EQ(bare->channels.size(), 4u);
    // Float channels are the double pixel rounded once; threads do not change a bit.
    auto renderer = ReferenceRenderer::make(s, ReferenceOptions{.progress = false});
    ASSERT_TRUE(renderer);
    auto threaded = renderReference(s, ReferenceOptions{.threads = 4, .progress = false});
    ASSERT_TRUE(threaded);
    for (int j = 0; j < 3; ++j)
        for (int i = 0; i < 5; ++i) {
            const ReferencePixel p = renderer->pixel(i, j);
            const std::size_t k = std::size_t(j) * 5 + i;
            EXPECT_EQ(full->channels[0].values[k], float(p.color.r));
            EXPECT_EQ(full->channels[2].values[k], float(p.color.b));
            EXPECT_EQ(full->channels[3].values[k], float(p.alpha));
            EXPECT_EQ(full->channels[8].values[k], float(p.diffuse.g));
            for (std::size_t c = 0; c < 4; ++c)
                EXPECT_EQ(threaded->channels[c].values[k], full->channels[c].values[k]);
        }
}

TEST(ReferenceSurfaces, PerspectiveCameraOrientation) {
    // Looking down -z from the origin with y up: a marker at the top-left of the view must
    // land in the top-left pixel; a camera ray must match the formula of the convention.
    Scene s;
    s.image.width = 8;
    s.image.height = 4;
    s.camera.position = {0.0, 0.0, 0.0};
    s.camera.forward = {0.0, 0.0, -1.0};
    s.camera.up = {0.0, 1.0, 0.0};
    s.camera.fov_y_deg = 90.0;
    auto rays = CameraRays::make(s.camera, 8, 4);
    ASSERT_TRUE(rays);
    const reference::Ray r = rays->ray(0, 0);
    const double t = std::tan(45.0 * kDeg);
    const glm::dvec3 expected = glm::normalize(glm::dvec3(0, 0, -1) +
                                               glm::dvec3(1, 0, 0) * (-7.0 / 8.0 * t * 2.0) +
                                               glm::dvec3(0, 1, 0) * (3.0 / 4.0 * t));
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(r.direction[c], expected[c], 1e-15);
    // Orthographic: origin shifts by the same ndc, direction is forward.
    s.camera.projection = Projection::Orthographic;
    s.camera.ortho_half_height = 2.0;
    auto ortho = CameraRays::make(s.camera, 8, 4);
    ASSERT_TRUE(ortho);
    const reference::Ray o = ortho->ray(7, 3);
    EXPECT_NEAR(o.origin.x, 7.0 / 8.0 * 2.0 * 2.0, 1e-15);
    EXPECT_NEAR(o.origin.y, -3.0 / 4.0 * 2.0, 1e-15);
    EXPECT_EQ(o.direction, glm::dvec3(0, 0, -1));

    // A small quad facing +z at the top-left of the perspective view.
    s.camera.projection = Projection::Perspective;
    s.materials.push_back(material({1, 1, 1}));
    Mesh q;
    for (glm::vec3 p : {glm::vec3(-2.0f, 0.5f, -1), glm::vec3(-1.5f, 0.5f, -1),
                        glm::vec3(-1.5f, 1.0f, -1), glm::vec3(-2.0f, 1.0f, -1)})
        q.vertices.push_back(Vertex{.position = p, .normal = {0, 0, 1}});
    q.indices = {0, 1, 2, 0, 2, 3};
    s.meshes.push_back(q);
    s.instances.push_back(Instance{.mesh = 0, .object = 5});
    auto image = renderReference(s, ReferenceOptions{.progress = false});
    ASSERT_TRUE(image);
    const auto& object = channel(*image, "object.X").values;
    for (int j = 0; j < 4; ++j)
        for (int i = 0; i < 8; ++i)
            EXPECT_EQ(object[j * 8 + i], i == 0 && j == 0 ? 5.0f : -1.0f) << i << "," << j;
}

TEST(ReferenceSurfaces, TextureSamplingConventions) {
    using reference::sampleBilinear;
    using reference::srgbToLinear;
    using reference::wrapTexel;
    constexpr int kRepeat = 0x2901, kClamp = 0x812F, kMirror = 0x8370;
    // GL 4.5 table 8.20 on a size-4 axis.
    EXPECT_EQ(wrapTexel(-1, 4, kRepeat), 3);
    EXPECT_EQ(wrapTexel(5, 4, kRepeat), 1);
    EXPECT_EQ(wrapTexel(-1, 4, kClamp), 0);
    EXPECT_EQ(wrapTexel(9, 4, kClamp), 3);
    EXPECT_EQ(wrapTexel(-1, 4, kMirror), 0);
    EXPECT_EQ(wrapTexel(4, 4, kMirror), 3);
    EXPECT_EQ(wrapTexel(5, 4, kMirror), 2);
    EXPECT_EQ(wrapTexel(8, 4, kMirror), 0);
    EXPECT_EQ(wrapTexel(1e300, 4, kRepeat), 0);

    // 2x2: top row red, white; bottom row black, blue. v = 0 is the top row.
    Texture t{.name = "t", .width = 2, .height = 2,
              .rgba8 = {255, 0, 0, 255, 255, 255, 255, 255, 0, 0, 0, 0, 0, 0, 255, 255}};
    t.srgb = false;
    t.sampler.wrap_s = t.sampler.wrap_t = kClamp;
    EXPECT_EQ(sampleBilinear(t, {0.25, 0.25}), glm::dvec4(1, 0, 0, 1));  // texel centre
    EXPECT_EQ(sampleBilinear(t, {0.75, 0.75}), glm::dvec4(0, 0, 1, 1));
    const glm::dvec4 mid = sampleBilinear(t, {0.5, 0.5});
    EXPECT_DOUBLE_EQ(mid.r, 0.5);
    EXPECT_DOUBLE_EQ(mid.g, 0.25);
    EXPECT_DOUBLE_EQ(mid.b, 0.5);
    EXPECT_DOUBLE_EQ(mid.a, 0.75);
    // sRGB decodes each texel before blending: the midpoint of 0 and 128 is half of
    // decode(128/255), not decode(64/255).
    t.srgb = true;
    t.rgba8 = {0, 0, 0, 255, 128, 128, 128, 255, 0, 0, 0, 255, 128, 128, 128, 255};
    const glm::dvec4 s = sampleBilinear(t, {0.5, 0.25});
    EXPECT_DOUBLE_EQ(s.r, 0.5 * srgbToLinear(128.0 / 255.0));
    EXPECT_DOUBLE_EQ(s.a, 1.0);
    EXPECT_NEAR(srgbToLinear(1.0), 1.0, 1e-15);
    EXPECT_NEAR(srgbToLinear(0.04045), 0.04045 / 12.92, 1e-17);
    // Repeat wraps between the last and the first column at u = 0.
    t.sampler.wrap_s = kRepeat;
    EXPECT_DOUBLE_EQ(sampleBilinear(t, {0.0, 0.25}).r, 0.5 * srgbToLinear(128.0 / 255.0));
    // Non-finite coordinates do not crash.
    const glm::dvec4 n = sampleBilinear(t, {std::nan(""), 1e308});
    EXPECT_TRUE(std::isfinite(n.r));
}

TEST(ReferenceSurfaces, TexturedColourInTheRender) {
    Scene s = emptyScene();
    Material m = material({0.5, 1.0, 1.0});
    m.base_texture.texture = 0;
    addQuad(s, m, 0.0, 1);
    // One sRGB texel: C_dif = colour x decode(texel) x vertex colour.
    s.textures.push_back(Texture{.name = "t", .width = 1, .height = 1,
                                 .rgba8 = {200, 100, 50, 255}});
    s.meshes[0].has_vertex_colors = true;
    for (Vertex& v : s.meshes[0].vertices) v.color = {1.0f, 0.5f, 1.0f, 1.0f};
    const glm::dvec3 c_dif = m.color *
                             glm::dvec3(reference::srgbToLinear(200 / 255.0),
                                        reference::srgbToLinear(100 / 255.0),
                                        reference::srgbToLinear(50 / 255.0)) *
                             glm::dvec3(1.0, 0.5, 1.0);
    expectRel(centre(s).color, litFromAbove(m, c_dif), "textured");
}

TEST(ReferenceSurfaces, TextureTransformMovesTheLookup) {
    // A 2x1 clamped texture, black | white; the centre pixel's UV is (0.25, 0.5) on the left.
    Scene s = emptyScene();
    Material m = material({1.0, 1.0, 1.0});
    m.base_texture.texture = 0;
    m.k_specular = 0.0;
    addQuad(s, m, 0.0, 1);
    for (Vertex& v : s.meshes[0].vertices)
        v.uv0 = {0.25f, 0.5f};  // constant UV: the transform alone decides the texel
    Texture t{.name = "t", .width = 2, .height = 1, .rgba8 = {0, 0, 0, 255, 255, 255, 255, 255}};
    t.sampler.wrap_s = t.sampler.wrap_t = 0x812F;
    s.textures.push_back(t);
    expectRel(centre(s).diffuse, glm::dvec3(0.0), "untransformed: black texel");
    // Offset by 0.5: uv' = (0.75, 0.5), the white texel's centre.
    s.materials.back().base_texture.uv_offset = {0.5, 0.0};
    expectRel(centre(s).diffuse, kIntensity * 0.6 * std::cos(kTheta), "offset: white texel");
    // Scale by 3: uv' = (0.75, 1.5), white again (v clamps).
    s.materials.back().base_texture.uv_offset = {0.0, 0.0};
    s.materials.back().base_texture.uv_scale = {3.0, 3.0};
    expectRel(centre(s).diffuse, kIntensity * 0.6 * std::cos(kTheta), "scale: white texel");
}

TEST(ReferenceSurfaces, InvalidScenesAreErrorsNotCrashes) {
    auto fails = [](const Scene& s) {
        auto r = ReferenceRenderer::make(s, ReferenceOptions{.progress = false});
        if (r) return false;
        EXPECT_EQ(r.error().code, ExitCode::BadInput);
        EXPECT_FALSE(r.error().message.empty());
        return true;
    };
    Scene s = emptyScene();
    addQuad(s, material({0.5, 0.5, 0.5}), 0.0, 1);
    ASSERT_FALSE(fails(s));
    Scene bad_index = s;
    bad_index.meshes[0].indices[2] = 99;
    EXPECT_TRUE(fails(bad_index));
    Scene bad_mesh = s;
    bad_mesh.instances[0].mesh = 4;
    EXPECT_TRUE(fails(bad_mesh));
    Scene bad_material = s;
    bad_material.meshes[0].material = 9;
    EXPECT_TRUE(fails(bad_material));
    Scene bad_texture = s;
    bad_texture.materials[1].base_texture.texture = 0;
    EXPECT_TRUE(fails(bad_texture));
    bad_texture.textures.push_back(Texture{.name = "short", .width = 2, .height = 2,
                                           .rgba8 = {1, 2, 3}});
    EXPECT_TRUE(fails(bad_texture));
    Scene bad_camera = s;
    bad_camera.camera.up = bad_camera.camera.forward;
    EXPECT_TRUE(fails(bad_camera));
    Scene bad_size = s;
    bad_size.image.width = 0;
    EXPECT_TRUE(fails(bad_size));
    auto bad_cutoff = ReferenceRenderer::make(s, ReferenceOptions{.cutoff = -1.0});
    EXPECT_FALSE(bad_cutoff);
    // No materials at all (hand-built scenes): the default material is used.
    Scene bare;
    bare.image.width = bare.image.height = 2;
    bare.meshes.push_back(quadMesh(0.0, -10, 10, -10, 10, -1));
    bare.instances.push_back(Instance{});
    EXPECT_FALSE(fails(bare));
}
