// C++ side of shaders/common/bindings.glsl; tests/gl/test_shader_variants.cpp checks they
// agree. The G-buffer's units come from frame/gbuffer_layout.h.
#pragma once

namespace gbr::binding {
inline constexpr unsigned kFrame = 2;
inline constexpr unsigned kCounters = 5;
inline constexpr unsigned kVolumeVertices = 6;
inline constexpr unsigned kVolumeInstances = 7;
inline constexpr unsigned kUnitBaseTexture = 3;
inline constexpr unsigned kUnitEmissiveTexture = 6;
inline constexpr unsigned kUnitNormalTexture = 8;
inline constexpr unsigned kUnitMetallicRoughnessTexture = 9;
inline constexpr unsigned kUnitLightTable = 10;
inline constexpr unsigned kUnitLightReachTable = 11;
inline constexpr unsigned kUnitMaterialTable = 12;
inline constexpr unsigned kUnitLightCells = 13;
inline constexpr unsigned kUnitLightIndices = 14;
}  // namespace gbr::binding
