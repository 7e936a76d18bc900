// The shadow maps of one frame (SPEC 4.5), decided before any GL call: which lights of the
// culled light list get a map, each map's views (one for a spot or directional light, six
// cube faces for a point light) and layers in the frame's one map array, and the records the
// shaders look the maps up with (shaders/common/shading.glsl, lightVisibility). Plain data:
// no GL. docs/shadows.md derives the bias the records carry.
#pragma once

#include "frame/scene_box.h"
#include "frame/view.h"
#include "lighting/light_list.h"
#include "scene/scene.h"

#include <glm/glm.hpp>

#include <span>
#include <string>
#include <vector>

namespace gbr {

// How a map's texels are addressed and what distance they hold.
enum class ShadowMapKind {
    Perspective = 0,   // spot: one perspective view, radial distance from the light
    Cube = 1,          // point: six 90-degree faces (GL's cube-map table), radial distance
    Orthographic = 2,  // directional: one view fitted to the scene's box, distance along l
};

// One view drawn into one layer of the map array.
struct ShadowMapLayer {
    ViewSetup view;   // shading origin 0: the shader's v_position is the light's view space
    int size = 0;     // texels per side drawn (the lower-left size x size of the layer)
    bool axial = false;  // stores distance along the view axis (orthographic), else radial
};

struct ShadowMap {
    std::size_t light = 0;        // index in the frame's LightList
    std::size_t scene_light = 0;  // index in the frame's input lights (Scene::lights)
    ShadowMapKind kind = ShadowMapKind::Perspective;
    int size = 0;
    ShadowFilter filter = ShadowFilter::Hard;
    int taps = 1;  // comparisons per side: 1 for hard, pcf_taps for pcf
    int first_layer = 0;
    int layers = 1;
};

// The widest spot cone a perspective map covers: at 85 degrees from the axis a texel is
// 1 / cos^2 = 130 times wider than on the axis; wider cones keep the map at 85 degrees, light
// beyond it casts no shadow, and the frame warns (docs/shadows.md).
inline constexpr double kMaxSpotMapHalfAngleDeg = 85.0;

// A map's record in the shadow records' uniform block (std140 vec4s), which
// shaders/common/shading.glsl reads with the same layout (its GBR_SHADOW_RECORD_VEC4S and
// GBR_MAX_SHADOW_MAPS; tests/gl/test_shadow_maps.cpp renders through it):
//   0..2  the rows of the affine map from shading space to the light's space (the light's view
//         space for a spot or directional light; the world's axes about the light for a point
//         light), where the distances are and from which the texel follows;
//   3     (kind, size, first layer, uv scale): uv = 0.5 (scale q.xy / -q.z + 1) for a spot,
//         0.5 (scale q.xy + 1) for a directional light; a point light picks its cube face;
//   4     (texel footprint factor, comparisons per side, near, 0).
// One record is one affine transform, so a lookup is one matrix product, a face select for a
// cube and the texel fetches (docs/benchmarks.md measures why that matters on llvmpipe).
inline constexpr int kShadowRecordVec4s = 5;
inline constexpr int kShadowRecordFootprint = 4;  // the vec4 whose x is the footprint factor
// The most maps a frame has: the uniform block holds the casting lights' ends (16 bytes) and
// kMaxShadowMaps records, 16336 bytes, within the 16384 every GL 4.5 implementation allows a
// uniform block. Lights past it get no map, and
// the frame names them as it names those the budget leaves out.
inline constexpr int kMaxShadowMaps = 204;

// A light the budget gave a smaller map than asked, or none (given 0).
struct ShadowBudgetCut {
    std::size_t scene_light = 0;
    int asked = 0;
    int given = 0;
    bool map_limit = false;  // given none because kMaxShadowMaps lights before it have maps
};

struct ShadowPlan {
    std::vector<ShadowMap> maps;
    std::vector<ShadowBudgetCut> cuts;  // what the budget took, in light-list order
    std::size_t budget_bytes = 0;
    std::vector<ShadowMapLayer> layers;
    int array_size = 0;  // the array's side: the largest map's size
    std::vector<glm::vec4> records;  // kShadowRecordVec4s per map, in shading space
    bool empty() const { return maps.empty(); }
    std::size_t bytes() const;  // the map array's texels (R32F) and the depth buffer's
};

// Whether two layers show the same texels of the same scene: the same view, size and
// distance (a light that did not move, or moved back).
bool sameShadowView(const ShadowMapLayer& a, const ShadowMapLayer& b);

// What the persistent map array holds, layer by layer, across frames (the renderer owns it):
// the view each layer was last drawn with. A layer whose view is unchanged is not drawn again;
// a new scene (setScene) clears it, since the geometry changed.
struct ShadowMapCache {
    std::vector<ShadowMapLayer> drawn;
    void clear() { drawn.clear(); }
};

// What the shadow-map pass did this frame, for --stats.
struct ShadowPassStats {
    std::size_t maps_rendered = 0;    // maps with at least one layer drawn
    std::size_t layers_rendered = 0;  // views drawn (6 per point light re-rendered)
};

// Gives every shadow-casting light of `list` a map, writes its index into the record's
// extras.x, and returns the plan. `lights` are the frame's input lights (list.source indexes
// them), `camera` the frame's view (its shading space is the records'), `box` the scene's
// bounds, which a directional light's map is fitted to.
//
// The maps and their depth buffer fit in `budget_bytes` (--shadow-budget): every layer has the
// array's side, the largest map's, so while they do not fit the largest maps are halved
// (down to kMinShadowMapSize), and past that the last lights in list order get none; so do the
// casting lights past the first kMaxShadowMaps. Each light so treated is in ShadowPlan::cuts.
ShadowPlan planShadowMaps(std::span<const Light> lights, LightList& list, const ViewSetup& camera,
                          const SceneBox& box, std::size_t budget_bytes = std::size_t(512) << 20);

}  // namespace gbr
