// Binding points shared by every shader. Mirrored by passes/bindings.h; a test checks that
// both files agree, so change them together. The G-buffer's texture units (0, 1, 2, 4, 7)
// come from its layout description (engine/frame/gbuffer_layout.cpp) as
// GBR_GBUFFER_<NAME>_UNIT defines; a test checks they do not collide with these.
#define GBR_BINDING_FRAME 2         // UBO: FrameUniforms
#define GBR_BINDING_SHADOW_RECORDS 3 // UBO: ShadowRecords, per shadow map its lookup record
#define GBR_UNIT_BASE_TEXTURE 3     // texture units
#define GBR_UNIT_EMISSIVE_TEXTURE 6
#define GBR_UNIT_NORMAL_TEXTURE 8
#define GBR_BINDING_COUNTERS 5      // SSBO: evaluated pixel-light pairs (lo, hi words)
#define GBR_UNIT_METALLIC_ROUGHNESS_TEXTURE 9
#define GBR_UNIT_LIGHT_TABLE 10       // samplerBuffer: GpuLight[], sorted directional, point, spot
#define GBR_UNIT_LIGHT_REACH_TABLE 11 // samplerBuffer: vec4 reach sphere per light, same order
#define GBR_UNIT_MATERIAL_TABLE 12    // samplerBuffer: GpuMaterial[]
#define GBR_UNIT_LIGHT_CELLS 13       // usamplerBuffer: (offset, count) per tile or cluster
#define GBR_UNIT_LIGHT_INDICES 14     // usamplerBuffer: light indices, every list in cell order
#define GBR_UNIT_SHADOW_MAPS 15       // sampler2DArray: every shadow map's layers (R32F distances)
#define GBR_BINDING_VOLUME_VERTICES 6  // SSBO: vec4 unit proxy meshes (strategy volumes)
#define GBR_BINDING_VOLUME_INSTANCES 7 // SSBO: per light volume, model matrix and light index
#define GBR_BINDING_TILE_LISTED 8      // SSBO: per tile, the lights the GPU culling listed (tiled_lighting.comp)
