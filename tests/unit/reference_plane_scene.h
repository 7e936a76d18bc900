// The small orthographic scene and lights the reference's shading tests share: a 9x9 image
// whose centre pixel looks straight down at the origin of a plane, where every closed form
// of SPEC 4 is easy to write.
#pragma once

#include "reference/reference_renderer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace gbr::test {

inline const double kDeg = std::numbers::pi / 180.0;

inline const glm::dvec3 kColor{0.5, 0.6, 0.7};
inline const glm::dvec3 kSpecColor{1.0, 0.9, 0.8};
inline const glm::dvec3 kIntensity{1.0, 0.8, 0.6};

// A 9x9 image whose centre pixel (4, 4) looks at the world origin, where a quad in the plane
// y = 0 (normal +y, CCW seen from above) lies. The quad spans x in [-4, 12], z in [-8, 8]:
// its diagonal misses the origin, and every coordinate is a small power-of-two multiple, so
// the barycentric interpolation at the origin is exact.
inline Scene planeScene() {
    Scene s;
    s.image.width = 9;
    s.image.height = 9;
    s.image.background = {0.01, 0.02, 0.03};
    s.camera.projection = Projection::Orthographic;
    s.camera.position = {0.0, 5.0, 0.0};
    s.camera.forward = {0.0, -1.0, 0.0};
    s.camera.up = {0.0, 0.0, -1.0};
    s.camera.ortho_half_height = 1.0;
    s.camera.near = 0.1;
    s.camera.far = 100.0;
    Material m;
    m.color = kColor;
    m.specular_color = kSpecColor;
    m.k_ambient = 0.1;
    m.k_diffuse = 0.6;
    m.k_specular = 0.3;
    m.shininess = 12.0;
    s.materials.push_back(m);
    Mesh quad;
    quad.name = "quad";
    const glm::vec3 n(0.0f, 1.0f, 0.0f);
    for (glm::vec3 p : {glm::vec3(-4, 0, -8), glm::vec3(12, 0, -8), glm::vec3(12, 0, 8),
                        glm::vec3(-4, 0, 8)})
        quad.vertices.push_back(Vertex{.position = p, .normal = n});
    quad.indices = {0, 2, 1, 0, 3, 2};
    quad.material = 0;
    s.meshes.push_back(quad);
    s.instances.push_back(Instance{.mesh = 0, .object = 3});
    return s;
}

// An orthographic camera whose view direction is tilted by `beta` from straight down towards
// +x, still centred on the origin: v = (-sin beta, cos beta, 0).
inline void tiltCamera(Scene& s, double beta) {
    s.camera.forward = {std::sin(beta), -std::cos(beta), 0.0};
    s.camera.position = -s.camera.forward * 5.0;
    s.camera.up = {0.0, 0.0, -1.0};
}

inline Light directional(const glm::dvec3& travel, const glm::dvec3& intensity = kIntensity) {
    Light l;
    l.type = LightType::Directional;
    l.direction = glm::normalize(travel);
    l.intensity = intensity;
    return l;
}

inline Light point(const glm::dvec3& position, const glm::dvec3& abc) {
    Light l;
    l.type = LightType::Point;
    l.position = position;
    l.attenuation = abc;
    l.intensity = kIntensity;
    return l;
}

// A spot 2 m above the origin, its axis tilted by `alpha` from straight down, so the origin
// sees it at cos_phi = cos(alpha) and from distance 2 along -n.
inline Light spot(double alpha, double cutoff_deg) {
    Light l;
    l.type = LightType::Spot;
    l.position = {0.0, 2.0, 0.0};
    l.direction = {std::sin(alpha), -std::cos(alpha), 0.0};
    l.attenuation = {1.0, 0.0, 0.0};
    l.cutoff_deg = cutoff_deg;
    l.intensity = kIntensity;
    return l;
}

inline ReferencePixel centre(const Scene& scene, ReferenceOptions options = {}) {
    options.progress = false;
    auto renderer = ReferenceRenderer::make(scene, options);
    EXPECT_TRUE(renderer) << renderer.error().message;
    return renderer->pixel(4, 4);
}

}  // namespace gbr::test
