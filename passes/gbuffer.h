// The G-buffer of the `full` layout (SPEC 5): the accuracy baseline, 32-bit floats throughout.
//   position  RGBA32F  view-space xyz, w = 1 on surfaces (0 = no geometry)
//   normal    RGBA32F  unit view-space normal, w = material index
//   albedo    RGBA32F  C_dif
//   ids       RG32UI   object + 1, triangle + 1 (only when something reads them: dumps)
//   emission  RGBA32F  emission x emissive texture (only when a material has one)
//   depth     DEPTH32F reversed-Z
#pragma once

#include "gl/framebuffer.h"
#include "gl/texture.h"
#include "util/error.h"

#include <string>
#include <vector>

namespace gbr {

struct AttachmentInfo {
    std::string name;
    std::string format;
    int bytes_per_pixel = 0;
};

// The attachments of the full layout, as allocated by createGBuffer (pure data, for plans).
std::vector<AttachmentInfo> fullLayoutAttachments(bool with_ids, bool with_emission);
int totalBytesPerPixel(const std::vector<AttachmentInfo>& attachments);

struct GBuffer {
    int width = 0;
    int height = 0;
    gl::Texture2D position;
    gl::Texture2D normal;
    gl::Texture2D albedo;
    gl::Texture2D ids;  // empty unless requested
    gl::Texture2D emission;  // RGBA32F, only when some material has an emissive texture
    gl::Texture2D depth;
    gl::Framebuffer framebuffer;
};

Result<GBuffer> createGBuffer(int width, int height, bool with_ids, bool with_emission);

// The linear HDR colour target the lighting and forward passes write, with the depth it tests
// against (the G-buffer's for deferred strategies, its own for forward).
// With `with_terms` (dumps) it also holds ambient, diffuse, specular, emission and the light
// count at colour attachments 1..5.
struct HdrTarget {
    gl::Texture2D color;  // RGBA32F
    std::vector<gl::Texture2D> terms;
    gl::Texture2D own_depth;
    gl::Framebuffer framebuffer;
};

inline constexpr int kTermAttachments = 5;

Result<HdrTarget> createHdrTarget(int width, int height, const gl::Texture2D* shared_depth,
                                  bool with_terms = false);

}  // namespace gbr
