// The scene's surfaces drawn from views other than the camera's (a spot light's frustum, a
// cube-map face, an orthographic cascade) through the depth-only path (geometry.vert with the
// view's own projection, depth_only.frag): the depth each view stores, turned back into a
// distance, matches the distance to the planes computed from the view alone, and an
// alpha-masked surface whose alpha is below its cutoff leaves no depth.
#include "support/gl_test_support.h"

#include "frame/view.h"
#include "gl/framebuffer.h"
#include "gl/texture.h"
#include "passes/draw_surfaces.h"
#include "passes/pass_state.h"
#include "passes/program_cache.h"
#include "passes/scene_resources.h"

#include <glm/gtc/matrix_transform.hpp>

namespace gbr::test {
namespace {

constexpr double kSquare = 0.8;          // side of the two small squares
constexpr double kOpaqueHeight = 0.5;    // the opaque square's plane
constexpr double kMaskedHeight = 1.0;    // the masked square's plane (alpha 0: never drawn)

// A large floor at y = 0, an opaque square above its centre and, above that, an alpha-masked
// square whose vertex alpha (0) is below its cutoff (0.5).
Scene viewScene() {
    Scene s = emptyScene(32, 32);
    Material floor = matteMaterial({0.5, 0.5, 0.5});
    floor.double_sided = true;  // face culling plays no part in what this test measures
    const int floor_material = addMaterial(s, floor);
    Material masked = floor;
    masked.alpha_mode = AlphaMode::Mask;
    masked.alpha_cutoff = 0.5;
    const int masked_material = addMaterial(s, masked);
    const int plane = addMesh(s, PrimitiveKind::Plane);
    s.meshes.push_back(s.meshes[std::size_t(plane)]);
    for (Vertex& v : s.meshes.back().vertices) v.color.a = 0.0f;
    const int clear_plane = int(s.meshes.size()) - 1;
    addInstance(s, plane, glm::scale(glm::dmat4(1.0), glm::dvec3(100.0)), floor_material);
    addInstance(s, plane,
                glm::scale(glm::translate(glm::dmat4(1.0), {0.0, kOpaqueHeight, 0.0}), glm::dvec3(kSquare)),
                floor_material);
    addInstance(s, clear_plane,
                glm::scale(glm::translate(glm::dmat4(1.0), {0.3, kMaskedHeight, 0.3}), glm::dvec3(kSquare)),
                masked_material);
    return s;
}

// The world ray through the centre of texel (i, j) (row 0 at the bottom, as GL stores it)
// of `view`, from its inverse matrices: perspective and orthographic alike.
Ray texelRay(const ViewSetup& view, int i, int j) {
    const double x = 2.0 * (i + 0.5) / view.width - 1.0, y = 2.0 * (j + 0.5) / view.height - 1.0;
    const glm::dmat4 to_world = glm::inverse(view.projection * view.view);
    auto unproject = [&](double depth) {
        const glm::dvec4 p = to_world * glm::dvec4(x, y, depth, 1.0);
        return glm::dvec3(p) / p.w;
    };
    const glm::dvec3 a = unproject(1.0), b = unproject(0.5);  // reversed-Z: 1 is the near plane
    return {a, glm::normalize(b - a)};
}

bool inSquare(const glm::dvec3& p, double cx, double cz, double margin) {
    return std::abs(p.x - cx) < kSquare / 2 - margin && std::abs(p.z - cz) < kSquare / 2 - margin;
}
bool nearSquareEdge(const glm::dvec3& p, double cx, double cz, double margin) {
    return !inSquare(p, cx, cz, margin) && inSquare(p, cx, cz, -margin);
}

struct ViewCase {
    const char* what;
    ViewSetup view;
};

TEST(ViewDraws, DepthOnlyDrawsFromAnyViewStoreTheDistanceToTheSurface) {
    sharedRenderer();
    const Scene scene = viewScene();
    auto uploaded = SceneResources::upload(scene);
    ASSERT_TRUE(uploaded) << uploaded.error().message;
    ProgramCache programs;
    auto program = programs.get("geometry.vert", "depth_only.frag", ShaderFeatures{});
    ASSERT_TRUE(program) << program.error().message;

    Camera spot;  // a spot light's frustum: above the squares, looking down at an angle
    spot.position = {0.6, 3.0, 0.9};
    spot.forward = glm::normalize(glm::dvec3(0.0, 0.0, 0.0) - spot.position);
    spot.up = {0.0, 0.0, -1.0};
    spot.fov_y_deg = 50.0;
    spot.near = 0.2;
    spot.far = 40.0;
    Camera cascade;  // an orthographic cascade straight down
    cascade.position = {0.0, 6.0, 0.0};
    cascade.forward = {0.0, -1.0, 0.0};
    cascade.up = {0.0, 0.0, -1.0};
    cascade.projection = Projection::Orthographic;
    cascade.ortho_half_height = 1.0;
    cascade.near = 0.5;
    cascade.far = 20.0;
    const ViewCase cases[] = {
        {"spot frustum", makeViewSetup(spot, 48, 32)},
        {"cube face -Y", cubeFaceView({0.1, 2.5, -0.1}, 3, 32, 0.1, std::numeric_limits<double>::infinity())},
        {"orthographic cascade", makeViewSetup(cascade, 40, 40)},
    };
    for (const ViewCase& c : cases) {
        const ViewSetup& v = c.view;
        gl::Texture depth = gl::Texture::create("view depth", PixelFormat::Depth32F, v.width, v.height);
        gl::Framebuffer fb = gl::Framebuffer::create("view depth");
        fb.attachDepth(depth);
        fb.setDrawBuffers(0);
        ASSERT_TRUE(fb.checkComplete(c.what));
        fb.bind();
        applyPassState({.depth_test = true, .depth_func = GL_GREATER, .depth_write = true,
                        .viewport_width = v.width, .viewport_height = v.height});
        const float far = 0.0f;  // reversed-Z
        glClearNamedFramebufferfv(fb.id(), GL_DEPTH, 0, &far);
        drawSurfaces(*uploaded, v, **program, SurfaceSet::Opaque);
        std::vector<float> stored(std::size_t(v.width * v.height));
        glGetTextureImage(depth.id(), 0, GL_DEPTH_COMPONENT, GL_FLOAT, GLsizei(stored.size() * 4), stored.data());
        ASSERT_STREQ(gl::takeGlError(), "") << c.what;

        // One texel's footprint on the squares' plane (at most this near the view), so texels
        // that a square's edge crosses are left out.
        const double margin =
            glm::length(hitPlaneY(texelRay(v, 0, 0), kOpaqueHeight) - hitPlaneY(texelRay(v, 1, 0), kOpaqueHeight));
        const glm::dmat4 inverse_projection = glm::inverse(v.projection);
        int on_square = 0, under_mask = 0, checked = 0;
        for (int j = 0; j < v.height; ++j)
            for (int i = 0; i < v.width; ++i) {
                const Ray ray = texelRay(v, i, j);
                const glm::dvec3 at_square = hitPlaneY(ray, kOpaqueHeight);
                const glm::dvec3 at_mask = hitPlaneY(ray, kMaskedHeight);
                if (nearSquareEdge(at_square, 0.0, 0.0, margin)) continue;
                const bool square = inSquare(at_square, 0.0, 0.0, margin);
                const glm::dvec3 hit = square ? at_square : hitPlaneY(ray, 0.0);
                // The stored depth back to view space: the view-space depth of what was drawn.
                const double x = 2.0 * (i + 0.5) / v.width - 1.0, y = 2.0 * (j + 0.5) / v.height - 1.0;
                const glm::dvec4 p = inverse_projection * glm::dvec4(x, y, double(stored[std::size_t(j * v.width + i)]), 1.0);
                const double stored_depth = -p.z / p.w;
                const double expected = -(v.view * glm::dvec4(hit, 1.0)).z;
                // Float depth: 2^-24 relative in the stored value, amplified by at most
                // (distance / near) for the perspective views: well under 1e-4 relative here,
                // while the surfaces this distinguishes differ by more than 10 %.
                ASSERT_NEAR(stored_depth, expected, 1e-4 * expected) << c.what << " texel " << i << "," << j;
                on_square += square;
                under_mask += !square && inSquare(at_mask, 0.3, 0.3, margin);
                ++checked;
            }
        EXPECT_GT(checked, v.width * v.height / 2) << c.what;
        EXPECT_GT(on_square, 4) << c.what << ": the opaque square is in view";
        EXPECT_GT(under_mask, 4) << c.what << ": texels under the masked square show the floor";
    }
}

}  // namespace
}  // namespace gbr::test
