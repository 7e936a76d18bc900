// The default lights of a glTF file that has none (SPEC 3), after the three-point lighting of
// photography: a key light from above and to the left of the camera, a weaker fill from the
// right at about eye height that opens up the key's shadow side, a rim light from behind that
// separates the silhouette from the background, and an ambient level at which a surface none
// of them reaches still shows its colour. All directional, so they suit a model of any size,
// and placed in the camera's frame, so that whatever the camera sees is lit (they follow
// `--camera`). docs/gltf.md gives the directions, the values and how they were chosen.
#pragma once

#include "scene/scene.h"

#include <glm/glm.hpp>

#include <array>
#include <string>

namespace gbr {

struct RigLight {
    const char* role;      // "key", "fill", "rim"
    double azimuth_deg;    // around the camera's up axis from the view axis towards the eye:
                           // 0 = from the eye, positive = from the right, 180 = from behind
    double elevation_deg;  // above (positive) or below the camera's horizontal plane
    double intensity;
};

inline constexpr std::array<RigLight, 3> kDefaultRig{{
    {"key", -45.0, 45.0, 1.0},   // the Khronos sample viewer's key direction
    {"fill", 55.0, -10.0, 0.35},
    {"rim", 165.0, 30.0, 0.6},
}};
// Scene ambient of the rig: with a glTF material's k_ambient 0.1 it adds 0.15 x base colour,
// so a surface facing away from every light stays at ~40% sRGB for a light grey.
inline constexpr double kDefaultRigAmbient = 1.5;
// The rig's environment for metals (Scene::environment): a metal has no diffuse term, so
// under directional lights alone it shows only its highlights and the ambient 0.15 x base
// colour (DamagedHelmet's median sRGB value 0.20 against 0.5-0.7 for dielectric models). A
// uniform environment of radiance I_env reflected by a metal gives I_env x F0 = I_env x base
// colour (what image-based lighting gives a rough metal), here m x I_env x C_dif: 0.5 puts a
// metal near a dielectric of the same colour under the rig's lights (docs/gltf.md,
// "Metals under the rig"). Dielectrics (m = 0) are unchanged.
inline constexpr double kDefaultRigEnvironment = 0.5;
// The background of a glTF rendered as a scene: a neutral dark grey (linear; 0.247 in sRGB,
// 63 of 255), lighter than black so dark parts and silhouettes stay visible, darker than
// almost every lit surface. A scene file's background stays as written.
inline constexpr double kGltfBackground = 0.05;

// Replaces the scene's lights and ambient with the rig for Scene::camera and sets
// Scene::default_lights.
void applyDefaultRig(Scene& scene);

// "key, fill and rim directional lights (...) and ambient 1.5", for the --verbose note.
std::string describeDefaultRig();

}  // namespace gbr
