// C++ side of shaders/common/bindings.glsl; tests/gl/test_shader_variants.cpp checks they
// agree. The G-buffer's units come from frame/gbuffer_layout.h.
#pragma once

namespace gbr::binding {

// Every binding point, listed once: X(constant, the GLSL define, value). The constants and the
// tables below follow from these lists, so a test that walks a table checks a new entry too.
// Buffer binding points: the uniform blocks, then the storage buffers.
#define GBR_BUFFER_BINDINGS(X)                                                                 \
    X(kFrame, "GBR_BINDING_FRAME", 2)                  /* UBO: FrameUniforms */                \
    X(kShadowRecords, "GBR_BINDING_SHADOW_RECORDS", 3) /* UBO: ShadowRecords */                \
    X(kCounters, "GBR_BINDING_COUNTERS", 5)            /* SSBO: evaluated pixel-light pairs */ \
    X(kVolumeVertices, "GBR_BINDING_VOLUME_VERTICES", 6) /* SSBO: unit proxy meshes */          \
    X(kVolumeInstances, "GBR_BINDING_VOLUME_INSTANCES", 7) /* SSBO: per light volume */ \
    X(kTileListed, "GBR_BINDING_TILE_LISTED", 8)       /* SSBO: per tile, its listed lights */
// Texture units: the material textures, then the tables and light lists (buffer textures).
#define GBR_TEXTURE_UNITS(X)                                                       \
    X(kUnitBaseTexture, "GBR_UNIT_BASE_TEXTURE", 3)                                \
    X(kUnitEmissiveTexture, "GBR_UNIT_EMISSIVE_TEXTURE", 6)                        \
    X(kUnitNormalTexture, "GBR_UNIT_NORMAL_TEXTURE", 8)                            \
    X(kUnitMetallicRoughnessTexture, "GBR_UNIT_METALLIC_ROUGHNESS_TEXTURE", 9)     \
    X(kUnitLightTable, "GBR_UNIT_LIGHT_TABLE", 10)                                 \
    X(kUnitLightReachTable, "GBR_UNIT_LIGHT_REACH_TABLE", 11)                      \
    X(kUnitMaterialTable, "GBR_UNIT_MATERIAL_TABLE", 12)                           \
    X(kUnitLightCells, "GBR_UNIT_LIGHT_CELLS", 13)                                 \
    X(kUnitLightIndices, "GBR_UNIT_LIGHT_INDICES", 14)                             \
    X(kUnitShadowMaps, "GBR_UNIT_SHADOW_MAPS", 15)

#define GBR_BINDING_CONSTANT(constant, define, value) inline constexpr unsigned constant = value;
GBR_BUFFER_BINDINGS(GBR_BINDING_CONSTANT)
GBR_TEXTURE_UNITS(GBR_BINDING_CONSTANT)
#undef GBR_BINDING_CONSTANT

struct NamedBinding {
    const char* define;  // as bindings.glsl names it
    unsigned point;
};
#define GBR_BINDING_ROW(constant, define, value) {define, constant},
inline constexpr NamedBinding kBufferBindings[] = {GBR_BUFFER_BINDINGS(GBR_BINDING_ROW)};
inline constexpr NamedBinding kTextureUnits[] = {GBR_TEXTURE_UNITS(GBR_BINDING_ROW)};
#undef GBR_BINDING_ROW

}  // namespace gbr::binding
