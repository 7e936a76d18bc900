// Shared by the GL tests: one headless context per test executable, chosen by the
// GBR_TEST_BACKEND environment variable (egl or osmesa; CTest runs every GL test under both),
// and small helpers to build scenes in code and read pixels.
#pragma once

#include "gl/debug_output.h"
#include "platform/gl_context.h"
#include "render/renderer.h"
#include "scene/primitives.h"
#include "scene/scene.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <memory>
#include <string>

namespace gbr::test {

inline Backend backendUnderTest() {
    const char* name = std::getenv("GBR_TEST_BACKEND");
    if (name && std::string(name) == "osmesa") return Backend::OsMesa;
    if (name && std::string(name) == "egl") return Backend::Egl;
    return Backend::Auto;
}

inline std::string backendUnderTestName() {
    const char* name = std::getenv("GBR_TEST_BACKEND");
    return name ? name : "auto";
}

// The context and renderer live for the whole executable (made on first use).
inline Renderer& sharedRenderer() {
    static std::unique_ptr<GlContext> context;
    static std::unique_ptr<Renderer> renderer;
    if (!renderer) {
#ifdef GBR_GL_DEBUG
        constexpr bool kDebug = true;  // Debug builds print every GL error through KHR_debug
#else
        constexpr bool kDebug = false;
#endif
        auto made = createHeadlessContext({backendUnderTest(), kDebug}, nullptr);
        if (!made) {
            ADD_FAILURE() << made.error().message;
            std::abort();
        }
        context = std::move(*made);
        if (kDebug) gl::enableDebugOutput();
        renderer = std::make_unique<Renderer>();
    }
    return *renderer;
}

inline FrameResult renderOrFail(const Scene& scene, const RenderOptions& options = {}) {
    auto frame = sharedRenderer().render(scene, options);
    if (!frame) {
        ADD_FAILURE() << frame.error().message;
        return {};
    }
    return std::move(*frame);
}

// A scene with the default material at index 0 and nothing else; image w x h.
inline Scene emptyScene(int width, int height) {
    Scene s;
    s.image.width = width;
    s.image.height = height;
    s.materials.push_back(Material{.name = "default"});
    return s;
}

// A diffuse-only material: k_a 0.1, k_d 0.6, no specular.
inline Material matteMaterial(glm::dvec3 color) {
    Material m;
    m.name = "matte";
    m.color = color;
    m.k_ambient = 0.1;
    m.k_diffuse = 0.6;
    m.k_specular = 0.0;
    return m;
}

inline int addMaterial(Scene& s, Material m) {
    s.materials.push_back(std::move(m));
    return int(s.materials.size()) - 1;
}

inline int addMesh(Scene& s, PrimitiveKind kind, int segments = 0) {
    s.meshes.push_back(makePrimitive(kind, segments > 0 ? segments : defaultSegments(kind)));
    return int(s.meshes.size()) - 1;
}

inline void addInstance(Scene& s, int mesh, const glm::dmat4& transform, int material, int object = -1) {
    Instance i;
    i.mesh = mesh;
    i.transform = transform;
    i.material_override = material;
    i.object = object < 0 ? int(s.instances.size()) : object;
    s.instances.push_back(i);
}

inline void lookAt(Scene& s, glm::dvec3 eye, glm::dvec3 target, glm::dvec3 up = {0, 1, 0}) {
    s.camera.position = eye;
    s.camera.forward = glm::normalize(target - eye);
    s.camera.up = up;
}

// The world-space ray through the centre of pixel (i, j), computed from SPEC 2's camera
// definition independently of the renderer.
struct Ray {
    glm::dvec3 origin;
    glm::dvec3 direction;
};
inline Ray pixelRay(const Scene& s, int i, int j) {
    const Camera& c = s.camera;
    const glm::dvec3 right = glm::normalize(glm::cross(c.forward, c.up));
    const glm::dvec3 up = glm::cross(right, c.forward);
    const double ndc_x = 2.0 * (i + 0.5) / s.image.width - 1.0;
    const double ndc_y = 1.0 - 2.0 * (j + 0.5) / s.image.height;
    const double t = std::tan(glm::radians(c.fov_y_deg) * 0.5);
    const double aspect = double(s.image.width) / s.image.height;
    return {c.position, glm::normalize(c.forward + right * (ndc_x * t * aspect) + up * (ndc_y * t))};
}

// Where the pixel's ray meets the plane y = height.
inline glm::dvec3 hitPlaneY(const Ray& r, double height) {
    const double t = (height - r.origin.y) / r.direction.y;
    return r.origin + r.direction * t;
}

inline glm::vec4 pixel(const ImageRGBA& image, int i, int j) {
    const float* p = image.at(i, j);
    return {p[0], p[1], p[2], p[3]};
}

}  // namespace gbr::test
