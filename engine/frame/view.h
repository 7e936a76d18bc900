// The camera as matrices: view in double (world -> view space), reversed-Z projection with
// a [0, 1] depth range (glClipControl(GL_LOWER_LEFT, GL_ZERO_TO_ONE)), near -> 1, far -> 0,
// and the shading space the lighting works in. No GL here.
#pragma once

#include "scene/scene.h"

#include <glm/glm.hpp>

namespace gbr {

struct ViewSetup {
    int width = 0;
    int height = 0;
    glm::dvec3 eye{0.0};
    glm::dmat4 view{1.0};        // world -> view (camera at the origin looking down -z)
    glm::dmat4 projection{1.0};  // view -> clip, reversed-Z
    bool orthographic = false;
    // SPEC 4.3's shading space: view space (same axes) moved so that this point, near the
    // visible geometry and chosen per frame (frame/shading_origin.h), is its origin. Lights,
    // G-buffer positions and the eye live there: the eye at -shading_origin. Zero (the eye)
    // until a frame chooses one.
    glm::dvec3 shading_origin{0.0};  // in view space

    glm::dmat4 worldToShading() const;  // translate(-shading_origin) * view, in double
    glm::dvec3 eyeInShading() const { return -shading_origin; }
};

// Orthographic cameras have no infinite far plane; an infinite far becomes near + kOrthoDepth.
inline constexpr double kOrthoDepth = 1e7;

ViewSetup makeViewSetup(const Camera& camera, int width, int height);

// The view of face `face` (0..5: +X -X +Y -Y +Z -Z, GL's cube-map order) of a cube map of
// side `side` texels centred at `center`: a 90-degree square perspective between `near` and
// `far` (may be infinite), oriented as GL samples cube maps (its table of major axes), so
// that the texel a direction d reads is the texel the face's draw wrote for d. A point
// light's shadow map draws the scene once per face with it.
ViewSetup cubeFaceView(const glm::dvec3& center, int face, int side, double near, double far);

}  // namespace gbr
