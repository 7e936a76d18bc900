// The fixed-function state a pass relies on, set in full by that pass before it draws, so
// that no pass inherits depth, blend, culling or clip state from the pass before it.
#pragma once

#include "gl/gl.h"

namespace gbr {

// Face culling, chosen per draw: drawSurface culls back faces of single-sided meshes, the
// light volumes cull front faces of their proxies. applyPassState turns it off.
enum class FaceCulling { None, Back, Front };

inline void applyFaceCulling(FaceCulling culling) {
    if (culling == FaceCulling::None) {
        glDisable(GL_CULL_FACE);
        return;
    }
    glEnable(GL_CULL_FACE);
    glCullFace(culling == FaceCulling::Back ? GL_BACK : GL_FRONT);
}

struct PassState {
    bool depth_test = false;
    GLenum depth_func = GL_ALWAYS;
    bool depth_write = false;
    // "over" blending of premultiplied-by-alpha colour (the transparency pass); off otherwise.
    bool blend_over = false;
    // Additive blending, colour and alpha (the light volumes add each light's share).
    bool blend_add = false;
    // No near/far clipping, depth clamped to [0, 1] instead (the light volumes: a proxy that
    // crosses the near or far plane still covers every pixel it holds).
    bool depth_clamp = false;
    // Polygon offset in units of the depth buffer's resolution (glPolygonOffset(0, units)),
    // 0 = off. The transparency pass pushes its surfaces back by a few units so that one lying
    // in an opaque surface's plane is behind it everywhere, as the reference decides such
    // ties, instead of in front wherever its depth happens to round nearer (docs/accuracy.md,
    // "Coplanar hits").
    float depth_offset_units = 0.0f;
    int viewport_width = 0;
    int viewport_height = 0;
};

// Reversed-Z with a [0, 1] depth range (SPEC 4.3): clip control is set by every pass.
inline void applyPassState(const PassState& s) {
    glClipControl(GL_LOWER_LEFT, GL_ZERO_TO_ONE);
    if (s.depth_test) glEnable(GL_DEPTH_TEST);
    else glDisable(GL_DEPTH_TEST);
    glDepthFunc(s.depth_func);
    glDepthMask(s.depth_write ? GL_TRUE : GL_FALSE);
    if (s.blend_over) {
        glEnable(GL_BLEND);
        glBlendEquation(GL_FUNC_ADD);
        // rgb: C = a C_t + (1 - a) C_behind; alpha: A = a + (1 - a) A_behind, which is
        // 1 - prod(1 - a_i) over background and 1 over opaque, as the reference composites.
        glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    } else if (s.blend_add) {
        glEnable(GL_BLEND);
        glBlendEquation(GL_FUNC_ADD);
        glBlendFunc(GL_ONE, GL_ONE);
    } else {
        glDisable(GL_BLEND);
    }
    if (s.depth_clamp) glEnable(GL_DEPTH_CLAMP);
    else glDisable(GL_DEPTH_CLAMP);
    if (s.depth_offset_units != 0.0f) {
        glEnable(GL_POLYGON_OFFSET_FILL);
        glPolygonOffset(0.0f, s.depth_offset_units);
    } else {
        glDisable(GL_POLYGON_OFFSET_FILL);
    }
    applyFaceCulling(FaceCulling::None);  // per draw, by the passes that draw meshes
    glFrontFace(GL_CCW);
    glViewport(0, 0, s.viewport_width, s.viewport_height);
}

}  // namespace gbr
