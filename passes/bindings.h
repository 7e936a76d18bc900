// C++ side of shaders/common/bindings.glsl; tests/unit/test_bindings.cpp checks they agree.
#pragma once

namespace gbr::binding {
inline constexpr unsigned kLights = 0;
inline constexpr unsigned kMaterials = 1;
inline constexpr unsigned kFrame = 2;
inline constexpr unsigned kUnitGBufferPosition = 0;
inline constexpr unsigned kUnitGBufferNormal = 1;
inline constexpr unsigned kUnitGBufferAlbedo = 2;
inline constexpr unsigned kUnitBaseTexture = 3;
inline constexpr unsigned kUnitGBufferDepth = 4;
inline constexpr unsigned kUnitHdr = 5;
inline constexpr unsigned kUnitEmissiveTexture = 6;
inline constexpr unsigned kUnitGBufferEmission = 7;
inline constexpr unsigned kUnitNormalTexture = 8;
}  // namespace gbr::binding
