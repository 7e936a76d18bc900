// Binding points shared by every shader. Mirrored by passes/bindings.h; a test checks that
// both files agree, so change them together.
#define GBR_BINDING_LIGHTS 0        // SSBO: GpuLight[], sorted directional, point, spot
#define GBR_BINDING_MATERIALS 1     // SSBO: GpuMaterial[]
#define GBR_BINDING_FRAME 2         // UBO: FrameUniforms
#define GBR_UNIT_GBUFFER_POSITION 0 // texture units
#define GBR_UNIT_GBUFFER_NORMAL 1
#define GBR_UNIT_GBUFFER_ALBEDO 2
#define GBR_UNIT_BASE_TEXTURE 3
#define GBR_UNIT_GBUFFER_DEPTH 4
#define GBR_UNIT_HDR 5
#define GBR_UNIT_EMISSIVE_TEXTURE 6
#define GBR_UNIT_GBUFFER_EMISSION 7
#define GBR_UNIT_NORMAL_TEXTURE 8
