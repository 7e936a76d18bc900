// Strategy volumes (SPEC 5): the fullscreen lighting pass with point and spot lights compiled
// out (ambient, emission, directional lights), then the light-volume pass: per point light a
// sphere, per spot light a cone (lighting/light_volumes.h), drawn instanced with front faces
// culled, depth writes off and depth clamping on, depth-tested against a copy of the G-buffer
// depth (GL_LEQUAL: the surface lies in front of the proxy's back face), each fragment shading
// one light at its pixel and adding it into the radiance, the dump's terms and light count.
// Reads: the G-buffer, lights, the radiance (and terms). Creates: the depth copy (the G-buffer
// depth is sampled by the decode, so it cannot also be the attachment) and the proxy buffers.
#pragma once

#include "frame/pass_graph.h"

namespace gbr {

struct FrameContext;

void addVolumePasses(PassGraph& graph, const FrameContext& frame);

// The pass that adds each light's volume into the lit image (its versions are named after it).
inline constexpr const char* kLightVolumesPass = "light-volumes";

namespace resource {
inline constexpr const char* kVolumeDepth = "volume.depth";
inline constexpr const char* kVolumeVertices = "volume.vertices";
inline constexpr const char* kVolumeInstances = "volume.instances";
}  // namespace resource

}  // namespace gbr
