// The fullscreen triangle of every screen-space pass (lighting, outline, decode, tonemap,
// debug views): fullscreen.vert makes its three vertices from gl_VertexID, so the vertex
// array it binds has no attributes (FrameContext::fullscreen).
#pragma once

#include "gl/program.h"
#include "gl/vertex_array.h"

namespace gbr {

inline void drawFullscreen(const gl::Program& program, const gl::VertexArray& fullscreen) {
    program.use();
    fullscreen.bind();
    glDrawArrays(GL_TRIANGLES, 0, 3);
}

}  // namespace gbr
