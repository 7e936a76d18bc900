// Scenes and measures shared by the tests that hold one lighting strategy against another
// (tests/gl/test_culled_strategies.cpp, test_volumes_strategy.cpp,
// test_strategies_agree.cpp).
#pragma once

#include "support/gl_test_support.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>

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

inline Light pointLight(glm::dvec3 position, double intensity) {
    Light l;
    l.type = LightType::Point;
    l.position = position;
    l.intensity = glm::dvec3(intensity);
    return l;
}

}  // namespace gbr::test
