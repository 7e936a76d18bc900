// Texture lookups of the reference renderer: bilinear at the base level, exactly as the GL
// sampler does it for a magnified texture, in double.
#pragma once

#include "scene/scene.h"

#include <glm/glm.hpp>

namespace gbr::reference {

// The sRGB electro-optical transfer function (IEC 61966-2-1), input and output in [0, 1].
double srgbToLinear(double encoded);

// GL's wrap of an integer texel coordinate (GL 4.5 table 8.20) for GL_REPEAT,
// GL_CLAMP_TO_EDGE and GL_MIRRORED_REPEAT; any other mode is treated as GL_REPEAT, the glTF
// default. `texel` is an integer-valued double so huge coordinates cannot overflow an int.
int wrapTexel(double texel, int size, int wrap_mode);

// Linear RGBA at `uv` (u right, v down: v = 0 is the top row of the stored image). Texel
// centres are at (k + 0.5) / size. For sRGB textures the rgb of each texel is decoded to
// linear before the four are blended (what GL does for SRGB8_ALPHA8); alpha is always
// linear. Non-finite coordinates sample at 0. The texture must hold width * height texels.
glm::dvec4 sampleBilinear(const Texture& texture, glm::dvec2 uv);

}  // namespace gbr::reference
