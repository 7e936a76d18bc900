// Scenes and measures shared by the tests that hold one lighting strategy against another
// (tests/gl/test_culled_strategies.cpp, test_volumes_strategy.cpp,
// test_strategies_agree.cpp).
#pragma once

#include "support/gl_test_support.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>

namespace gbr::test {

// The largest R, G or B of an image (the scale of the agreement bounds).
inline double peakOf(const ImageRGBA& image) {
    double peak = 0.0;
    for (std::size_t i = 0; i < image.pixels.size(); i += 4)
        for (int c = 0; c < 3; ++c) peak = std::max(peak, double(image.pixels[i + c]));
    return peak;
}

// A `side` x `side` shiny floor with a sphere and a torus on it, a little ambient.
inline Scene floorScene(int width, int height, double side = 12.0) {
    Scene s = emptyScene(width, height);
    Material m;
    m.name = "shiny";
    m.k_specular = 0.35;
    m.k_diffuse = 0.55;
    const int mat = addMaterial(s, m);
    addInstance(s, addMesh(s, PrimitiveKind::Plane), glm::scale(glm::dmat4(1.0), glm::dvec3(side, 1, side)), mat);
    addInstance(s, addMesh(s, PrimitiveKind::Sphere), glm::translate(glm::dmat4(1.0), glm::dvec3(0, 0.5, 0)), mat);
    addInstance(s, addMesh(s, PrimitiveKind::Torus), glm::translate(glm::dmat4(1.0), glm::dvec3(1.2, 0.3, 0.5)), 0);
    s.ambient = glm::dvec3(0.05);
    return s;
}

// The floor scene under 300 lights of every type, a seventh of them directional, with and
// without range, distance falloff and inner cones. `wide_spots`: every eleventh light that is a
// spot is wider than a hemisphere (a light volume bounds it by a sphere, not a cone).
inline Scene manyMixedLights(int width, int height, bool wide_spots) {
    Scene s = floorScene(width, height);
    lookAt(s, {0, 2.5, 4}, {0, 0.3, 0});
    for (int k = 0; k < 300; ++k) {
        Light l;
        l.type = k % 7 == 0 ? LightType::Directional : (k % 2 ? LightType::Point : LightType::Spot);
        const double a = k * 0.37;
        l.position = glm::dvec3(5.0 * std::cos(a) * (0.2 + 0.003 * k), 0.2 + 0.01 * (k % 50), 5.0 * std::sin(a) * (0.2 + 0.003 * k));
        l.direction = glm::normalize(glm::dvec3(-std::cos(a), -1.0, -std::sin(a)));
        l.intensity = glm::dvec3(0.02 + 0.01 * (k % 5), 0.03, 0.02);
        if (l.type == LightType::Directional) l.intensity *= 0.1;
        l.attenuation = k % 3 ? glm::dvec3(1, 0, 4) : glm::dvec3(0, 0, 1);
        if (k % 5 == 0) l.range = 1.5;
        if (k % 4 == 0) l.inner_deg = 15.0;
        l.cutoff_deg = wide_spots && k % 11 == 0 ? 95.0 : 35.0;
        s.lights.push_back(l);
    }
    return s;
}

inline Light pointLight(glm::dvec3 position, double intensity) {
    Light l;
    l.type = LightType::Point;
    l.position = position;
    l.intensity = glm::dvec3(intensity);
    return l;
}

}  // namespace gbr::test
