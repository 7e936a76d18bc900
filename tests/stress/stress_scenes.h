// The scenes of the stress suite: one small multi-light, multi-material scene and
// its hostile copies (moved far from the origin, scaled, seen through a long lens), plus one
// scene per hostile case of SPEC 4.1 and 4.3. Built in code because several cases (NaN
// normals, zero-area triangles, a light placed exactly on a pixel's hit point) cannot be
// written in a scene file. The bounds each scene is held to are in test_stress.cpp.
#pragma once

#include "support/gl_test_support.h"

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <limits>
#include <numbers>

namespace gbr::test::stress {

// Small images keep the whole suite (both backends, three GL renders and a reference per
// scene) within a couple of minutes on two cores.
inline constexpr int kWidth = 96;
inline constexpr int kHeight = 54;

inline Material phongMaterial(const char* name, glm::dvec3 color, double k_a, double k_d,
                              double k_s, double shininess) {
    Material m;
    m.name = name;
    m.color = color;
    m.k_ambient = k_a;
    m.k_diffuse = k_d;
    m.k_specular = k_s;
    m.shininess = shininess;
    return m;
}

// How the base scene is placed: world = offset + scale * local, and the camera `distance`
// times the scene's size (4 m, the floor) away with the field of view narrowed to frame the
// same picture. distance 0 is the nearby camera of the scene at the origin (5.9 m away, 30-degree field of view).
struct Placement {
    glm::dvec3 offset{0.0};
    double scale = 1.0;
    double distance = 0.0;
};

inline constexpr double kBaseSize = 4.0;

// A floor with a sphere, a rotated cube and a toon torus, lit by a directional, a point
// (with a range window) and a spot light, with ambient: every light type, Phong and toon,
// specular up to shininess 64. Distances and attenuations scale with the scene, so every
// placement has the same image up to rounding.
inline Scene baseScene(const Placement& at = {}) {
    Scene s = emptyScene(kWidth, kHeight);
    const double k = at.scale;
    auto place = [&](glm::dvec3 local) { return at.offset + k * local; };
    auto transform = [&](glm::dvec3 local, glm::dvec3 size, double yaw_deg = 0.0) {
        glm::dmat4 m = glm::translate(glm::dmat4(1.0), place(local));
        m = glm::rotate(m, glm::radians(yaw_deg), glm::dvec3(0, 1, 0));
        return glm::scale(m, k * size);
    };
    const int floor = addMaterial(s, phongMaterial("floor", {0.7, 0.7, 0.65}, 0.1, 0.6, 0.2, 8));
    const int blue = addMaterial(s, phongMaterial("blue", {0.2, 0.4, 0.8}, 0.1, 0.5, 0.4, 64));
    const int red = addMaterial(s, phongMaterial("red", {0.8, 0.25, 0.2}, 0.1, 0.7, 0.2, 16));
    Material toon = phongMaterial("toon", {0.3, 0.8, 0.3}, 0.1, 0.6, 0.3, 32);
    toon.model = ShadingModel::Toon;
    const int green = addMaterial(s, toon);
    addInstance(s, addMesh(s, PrimitiveKind::Plane), transform({0, 0, 0}, {kBaseSize, 1, kBaseSize}), floor);
    addInstance(s, addMesh(s, PrimitiveKind::Sphere, 48), transform({-0.7, 0.5, -0.2}, glm::dvec3(1.0)), blue);
    addInstance(s, addMesh(s, PrimitiveKind::Cube), transform({0.8, 0.35, 0.1}, glm::dvec3(0.7), 30.0), red);
    addInstance(s, addMesh(s, PrimitiveKind::Torus, 48), transform({0.1, 0.18, 1.0}, glm::dvec3(1.2)), green);
    s.ambient = {0.05, 0.05, 0.05};

    Light sun;
    sun.type = LightType::Directional;
    sun.direction = glm::normalize(glm::dvec3(-0.4, -1.0, -0.3));
    sun.intensity = {0.4, 0.4, 0.35};
    Light point;
    point.type = LightType::Point;
    point.position = place({1.5, 1.6, 1.2});
    point.intensity = {1.2, 1.0, 0.8};
    point.attenuation = {1.0, 0.0, 0.5 / (k * k)};
    point.range = 6.0 * k;
    Light spot;
    spot.type = LightType::Spot;
    spot.position = place({-1.5, 2.5, 1.0});
    spot.direction = glm::normalize(glm::dvec3(-0.7, 0.5, -0.2) - glm::dvec3(-1.5, 2.5, 1.0));
    spot.intensity = {0.9, 0.9, 1.2};
    spot.attenuation = {1.0, 0.0, 0.0};
    spot.cutoff_deg = 25.0;
    spot.exponent = 6.0;
    s.lights = {sun, point, spot};

    const glm::dvec3 target(0.0, 0.3, 0.0);
    const glm::dvec3 from(0.0, 2.2, 5.5);
    const double near_distance = glm::length(from - target);
    const double fov = 30.0;
    if (at.distance <= 0.0) {
        lookAt(s, place(from), place(target));
        s.camera.fov_y_deg = fov;
        s.camera.near = 0.1 * k;
        s.camera.far = 100.0 * k;
    } else {
        const double d = at.distance * kBaseSize;
        const glm::dvec3 dir = glm::normalize(from - target);
        lookAt(s, place(target + dir * d), place(target));
        s.camera.fov_y_deg = 2.0 * glm::degrees(std::atan(std::tan(glm::radians(fov / 2.0)) * near_distance / d));
        s.camera.near = 0.5 * d * k;
        s.camera.far = 2.0 * d * k;
    }
    return s;
}

// Reversed-Z at its limits: near 1e-3, far 1e6; five coplanar-facing layers 1e-3 apart at
// 1e3 (each smaller than the one behind it, so all are visible as rings), a small cube 2 cm
// from the eye and a backdrop at 5e5.
inline Scene depthLayersScene() {
    Scene s = emptyScene(kWidth, kHeight);
    lookAt(s, {0, 0, 0}, {0, 0, -1});
    s.camera.fov_y_deg = 30.0;
    s.camera.near = 1e-3;
    s.camera.far = 1e6;
    const int plane = addMesh(s, PrimitiveKind::Plane);
    const glm::dmat4 facing = glm::rotate(glm::dmat4(1.0), std::numbers::pi / 2, glm::dvec3(1, 0, 0));
    const glm::dvec3 colors[5] = {{0.8, 0.2, 0.2}, {0.2, 0.8, 0.2}, {0.2, 0.2, 0.8}, {0.8, 0.8, 0.2}, {0.8, 0.2, 0.8}};
    for (int i = 0; i < 5; ++i) {
        const int m = addMaterial(s, phongMaterial("layer", colors[i], 0.2, 0.6, 0.2, 20));
        const double size = 500.0 * std::pow(0.75, i);
        const glm::dmat4 t = glm::translate(glm::dmat4(1.0), glm::dvec3(0, 0, -1000.0 + 1e-3 * i)) * facing *
                             glm::scale(glm::dmat4(1.0), glm::dvec3(size, 1, size));
        addInstance(s, plane, t, m);
    }
    const int backdrop = addMaterial(s, phongMaterial("backdrop", {0.5, 0.5, 0.5}, 0.3, 0.7, 0.0, 1));
    addInstance(s, plane, glm::translate(glm::dmat4(1.0), glm::dvec3(0, 0, -5e5)) * facing *
                              glm::scale(glm::dmat4(1.0), glm::dvec3(1e6, 1, 1e6)), backdrop);
    const int near_cube = addMaterial(s, phongMaterial("near", {0.9, 0.6, 0.3}, 0.1, 0.6, 0.3, 40));
    addInstance(s, addMesh(s, PrimitiveKind::Cube),
                glm::scale(glm::translate(glm::dmat4(1.0), glm::dvec3(0.004, -0.0025, -0.02)), glm::dvec3(0.002)),
                near_cube);
    Light sun;
    sun.type = LightType::Directional;
    sun.direction = glm::normalize(glm::dvec3(0.3, -0.2, -1.0));
    sun.intensity = {0.8, 0.8, 0.8};
    Light point;
    point.type = LightType::Point;
    point.position = {50.0, 30.0, -900.0};
    point.intensity = {2e4, 2e4, 2e4};
    point.attenuation = {0.0, 0.0, 1.0};
    Light close;
    close.type = LightType::Point;
    close.position = {0.01, 0.005, -0.01};
    close.intensity = {1e-4, 1e-4, 1e-4};
    close.attenuation = {0.0, 0.0, 1.0};
    s.lights = {sun, point, close};
    s.ambient = {0.05, 0.05, 0.05};
    return s;
}

// A floor and a sphere seen around the mirror direction of a point light on the floor, with
// the given shininess on both; `fov_deg` narrows the view to the highlight.
inline Scene shininessScene(double shininess, double fov_deg) {
    Scene s = emptyScene(kWidth, kHeight);
    const int shiny = addMaterial(s, phongMaterial("shiny", {0.5, 0.6, 0.7}, 0.1, 0.4, 0.5, shininess));
    addInstance(s, addMesh(s, PrimitiveKind::Plane), glm::scale(glm::dmat4(1.0), glm::dvec3(8, 1, 8)), shiny);
    addInstance(s, addMesh(s, PrimitiveKind::Sphere, 64),
                glm::translate(glm::dmat4(1.0), glm::dvec3(0.35, 0.3, 0.0)) * glm::scale(glm::dmat4(1.0), glm::dvec3(0.6)),
                shiny);
    Light point;
    point.type = LightType::Point;
    point.position = {0.0, 1.0, -3.0};
    point.intensity = {1.0, 1.0, 1.0};
    point.attenuation = {1.0, 0.0, 0.1};
    s.lights = {point};
    s.ambient = {0.05, 0.05, 0.05};
    lookAt(s, {0.0, 1.0, 3.0}, {0.0, 0.0, 0.0});
    s.camera.fov_y_deg = fov_deg;
    return s;
}

// A spot straight above the origin at `height`, pointing down.
inline Light downSpot(double height, double cutoff_deg, double exponent) {
    Light l;
    l.type = LightType::Spot;
    l.position = {0.0, height, 0.0};
    l.direction = {0.0, -1.0, 0.0};
    l.cutoff_deg = cutoff_deg;
    l.exponent = exponent;
    return l;
}

// A floor with a cube, under one spot (cutoff, exponent), seen from above through a lens of
// `fov_deg` around the spot's footprint (a 0.001-degree cone lights a disc 2e-5 m wide).
inline Scene spotScene(double cutoff_deg, double exponent, double fov_deg) {
    Scene s = emptyScene(kWidth, kHeight);
    const int floor = addMaterial(s, phongMaterial("floor", {0.7, 0.7, 0.7}, 0.1, 0.6, 0.3, 10));
    addInstance(s, addMesh(s, PrimitiveKind::Plane), glm::scale(glm::dmat4(1.0), glm::dvec3(6, 1, 6)), floor);
    const int red = addMaterial(s, phongMaterial("red", {0.8, 0.3, 0.2}, 0.1, 0.6, 0.3, 10));
    addInstance(s, addMesh(s, PrimitiveKind::Cube),
                glm::translate(glm::dmat4(1.0), glm::dvec3(0.9, 0.25, -0.3)) * glm::scale(glm::dmat4(1.0), glm::dvec3(0.5)),
                red);
    s.lights = {downSpot(1.0, cutoff_deg, exponent)};
    s.lights[0].intensity = {2.0, 2.0, 2.0};
    s.ambient = {0.02, 0.02, 0.02};
    lookAt(s, {0.0, 2.0, 1e-3}, {0.0, 0.0, 0.0}, {0.0, 0.0, -1.0});
    s.camera.fov_y_deg = fov_deg;
    s.camera.near = 1e-3;
    return s;
}

// A point light lying exactly in the floor's plane (attenuation (0, 0, 1)), lighting a sphere
// beside it and, through the in-the-plane gate of SPEC 4.2, not the floor; a second light
// exactly on the hit point of pixel (pi, pj) of the floor (SPEC 4.1's on-the-point rule).
// With `floor_shininess` 0 the floor's highlight has no falloff: a gate that follows the
// rounding of dot(-l, n) near the light lets k_s I / d^2 through there.
inline Scene lightOnSurfaceScene(int pi, int pj, double floor_shininess = 16.0) {
    Scene s = emptyScene(kWidth, kHeight);
    const int floor = addMaterial(s, phongMaterial("floor", {0.6, 0.6, 0.6}, 0.1, 0.6, 0.3, floor_shininess));
    addInstance(s, addMesh(s, PrimitiveKind::Plane), glm::scale(glm::dmat4(1.0), glm::dvec3(4, 1, 4)), floor);
    const int blue = addMaterial(s, phongMaterial("blue", {0.3, 0.4, 0.8}, 0.1, 0.6, 0.3, 16));
    addInstance(s, addMesh(s, PrimitiveKind::Sphere, 48),
                glm::translate(glm::dmat4(1.0), glm::dvec3(0.6, 0.3, 0.0)) * glm::scale(glm::dmat4(1.0), glm::dvec3(0.6)),
                blue);
    lookAt(s, {0.0, 1.5, 2.5}, {0.0, 0.0, 0.0});
    s.camera.fov_y_deg = 50.0;
    Light on_floor;
    on_floor.type = LightType::Point;
    on_floor.position = {0.1, 0.0, 0.1};
    on_floor.intensity = {0.05, 0.05, 0.05};
    on_floor.attenuation = {0.0, 0.0, 1.0};
    Light at_hit;
    at_hit.type = LightType::Point;
    at_hit.position = hitPlaneY(pixelRay(s, pi, pj), 0.0);
    at_hit.intensity = {1e-6, 1e-6, 1e-6};
    at_hit.attenuation = {0.0, 0.0, 1.0};
    Light sun;
    sun.type = LightType::Directional;
    sun.direction = glm::normalize(glm::dvec3(0.2, -1.0, -0.4));
    sun.intensity = {0.3, 0.3, 0.3};
    s.lights = {on_floor, at_hit, sun};
    s.ambient = {0.05, 0.05, 0.05};
    return s;
}

// The base scene with every light and the ambient at `intensity` (1e-30 to 1e38): the image
// scales with it, until products overflow float and saturate (SPEC 4.3).
inline Scene intensityScene(double intensity) {
    Scene s = baseScene();
    for (Light& l : s.lights) l.intensity *= intensity;
    s.ambient *= intensity;
    // A light 5 cm above the floor: where intensity / d^2 is 400 times the light's own.
    Light low;
    low.type = LightType::Point;
    low.position = {-0.3, 0.05, 1.2};
    low.intensity = glm::dvec3(intensity);
    low.attenuation = {0.0, 0.0, 1.0};
    s.lights.push_back(low);
    return s;
}

// 65536 point lights in a 10 cm box 1 m above a floor, each 1/65536 of a unit light: every
// pixel sums all of them (no cutoff).
inline Scene manyLightsOnePixelScene() {
    Scene s = emptyScene(32, 18);
    const int floor = addMaterial(s, phongMaterial("floor", {0.7, 0.6, 0.5}, 0.1, 0.6, 0.3, 20));
    addInstance(s, addMesh(s, PrimitiveKind::Plane), glm::scale(glm::dmat4(1.0), glm::dvec3(2, 1, 2)), floor);
    lookAt(s, {0.0, 1.2, 1.6}, {0.0, 0.0, 0.0});
    s.camera.fov_y_deg = 50.0;
    constexpr int kSide = 16;  // 16^3 = 4096 positions x 16 colours
    for (int i = 0; i < 65536; ++i) {
        const int x = i % kSide, y = (i / kSide) % kSide, z = (i / (kSide * kSide)) % kSide;
        const int c = i / (kSide * kSide * kSide);
        Light l;
        l.type = LightType::Point;
        l.position = glm::dvec3(-0.05 + 0.1 * x / (kSide - 1), 0.95 + 0.1 * y / (kSide - 1), -0.05 + 0.1 * z / (kSide - 1));
        l.intensity = glm::dvec3(0.5 + 0.5 * (c % 4) / 3.0, 0.5 + 0.5 * (c / 4) / 3.0, 0.75) / 65536.0;
        l.attenuation = {1.0, 0.0, 1.0};
        s.lights.push_back(l);
    }
    s.ambient = {0.02, 0.02, 0.02};
    return s;
}

// A camera 1 m above a floor 2e5 m wide, looking 1.1 degrees down towards the horizon with an
// infinite far plane: depth and positions over five orders of magnitude in one image.
inline Scene grazingPlaneScene() {
    Scene s = emptyScene(kWidth, kHeight);
    const int floor = addMaterial(s, phongMaterial("floor", {0.6, 0.6, 0.6}, 0.1, 0.6, 0.3, 16));
    addInstance(s, addMesh(s, PrimitiveKind::Plane), glm::scale(glm::dmat4(1.0), glm::dvec3(2e5, 1, 2e5)), floor);
    const int red = addMaterial(s, phongMaterial("red", {0.8, 0.3, 0.2}, 0.1, 0.6, 0.3, 16));
    addInstance(s, addMesh(s, PrimitiveKind::Cube),
                glm::translate(glm::dmat4(1.0), glm::dvec3(0.5, 0.2, -6.0)) * glm::scale(glm::dmat4(1.0), glm::dvec3(0.4)),
                red);
    lookAt(s, {0.0, 1.0, 0.0}, {0.0, 0.0, -50.0});
    s.camera.fov_y_deg = 30.0;
    s.camera.far = std::numeric_limits<double>::infinity();
    Light sun;
    sun.type = LightType::Directional;
    sun.direction = glm::normalize(glm::dvec3(0.3, -0.5, -1.0));
    sun.intensity = {0.5, 0.5, 0.45};
    Light point;
    point.type = LightType::Point;
    point.position = {-0.5, 0.6, -4.0};
    point.intensity = {1.0, 0.8, 0.6};
    point.attenuation = {1.0, 0.0, 1.0};
    s.lights = {sun, point};
    s.ambient = {0.05, 0.05, 0.05};
    return s;
}

// A strip of triangles whose vertex normals are zero, NaN, infinite or valid (SPEC 4.3: fall
// back to the geometric normal, then to the direction towards the eye), with zero-area
// triangles (a repeated vertex, three collinear vertices) in between, single- and
// double-sided, over a floor.
inline Scene badNormalsScene() {
    Scene s = emptyScene(kWidth, kHeight);
    const int floor = addMaterial(s, phongMaterial("floor", {0.6, 0.6, 0.6}, 0.1, 0.6, 0.3, 16));
    addInstance(s, addMesh(s, PrimitiveKind::Plane), glm::scale(glm::dmat4(1.0), glm::dvec3(4, 1, 4)), floor);
    const float nan = std::numeric_limits<float>::quiet_NaN();
    const float inf = std::numeric_limits<float>::infinity();
    const glm::vec3 normals[] = {{0, 0, 0}, {nan, nan, nan}, {inf, 0, 0}, {0, 1, 0}, {nan, 1, 0}, {0, 0, 0}};
    Mesh m;
    m.name = "bad normals";
    constexpr int kColumns = 12;
    for (int i = 0; i <= kColumns; ++i) {
        const float x = -1.2f + 2.4f * float(i) / kColumns;
        for (int j = 0; j < 2; ++j) {
            Vertex v;
            v.position = {x, 0.2f + 0.7f * float(j), -0.3f * float(j) + 0.1f * float(i % 3)};
            v.normal = normals[(i + 2 * j) % 6];
            m.vertices.push_back(v);
        }
    }
    for (int i = 0; i < kColumns; ++i) {
        const std::uint32_t a = 2 * i, b = a + 1, c = a + 2, d = a + 3;
        m.indices.insert(m.indices.end(), {a, c, b, b, c, d});
        m.indices.insert(m.indices.end(), {a, a, c});  // a repeated vertex: zero area
    }
    // Three collinear vertices.
    const std::uint32_t base = std::uint32_t(m.vertices.size());
    for (int k = 0; k < 3; ++k) {
        Vertex v;
        v.position = {-0.5f + 0.5f * float(k), 0.5f, 0.2f};
        v.normal = {0, 0, 1};
        m.vertices.push_back(v);
    }
    m.indices.insert(m.indices.end(), {base, base + 1, base + 2});
    s.meshes.push_back(m);
    const int single = addMaterial(s, phongMaterial("single", {0.8, 0.5, 0.3}, 0.1, 0.6, 0.3, 20));
    Material two = phongMaterial("double", {0.3, 0.6, 0.8}, 0.1, 0.6, 0.3, 20);
    two.double_sided = true;
    const int twice = addMaterial(s, two);
    const int mesh = int(s.meshes.size()) - 1;
    addInstance(s, mesh, glm::translate(glm::dmat4(1.0), glm::dvec3(0, 0, -0.4)), single);
    addInstance(s, mesh,
                glm::translate(glm::dmat4(1.0), glm::dvec3(0, 0, 0.6)) *
                    glm::rotate(glm::dmat4(1.0), std::numbers::pi, glm::dvec3(0, 1, 0)),
                twice);
    lookAt(s, {0.0, 1.4, 2.6}, {0.0, 0.3, 0.0});
    s.camera.fov_y_deg = 50.0;
    Light point;
    point.type = LightType::Point;
    point.position = {0.5, 1.5, 1.0};
    point.intensity = {1.0, 1.0, 1.0};
    point.attenuation = {1.0, 0.0, 0.5};
    Light sun;
    sun.type = LightType::Directional;
    sun.direction = glm::normalize(glm::dvec3(-0.3, -1.0, -0.5));
    sun.intensity = {0.3, 0.3, 0.3};
    s.lights = {point, sun};
    s.ambient = {0.05, 0.05, 0.05};
    return s;
}

}  // namespace gbr::test::stress
