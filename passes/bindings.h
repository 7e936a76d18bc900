// C++ side of shaders/common/bindings.glsl; tests/gl/test_shader_variants.cpp checks they
// agree. The G-buffer's units come from frame/gbuffer_layout.h.
#pragma once

namespace gbr::binding {
inline constexpr unsigned kLights = 0;
inline constexpr unsigned kMaterials = 1;
inline constexpr unsigned kFrame = 2;
inline constexpr unsigned kLightCells = 3;
inline constexpr unsigned kLightIndices = 4;
inline constexpr unsigned kCounters = 5;
inline constexpr unsigned kVolumeVertices = 6;
inline constexpr unsigned kVolumeInstances = 7;
inline constexpr unsigned kUnitBaseTexture = 3;
inline constexpr unsigned kUnitEmissiveTexture = 6;
inline constexpr unsigned kUnitNormalTexture = 8;
inline constexpr unsigned kUnitMetallicRoughnessTexture = 9;
}  // namespace gbr::binding
