// The imported tables (the light list's records and reach spheres, the material table, the
// culled light lists) and the texture unit each is bound at for the shaders
// (shaders/common/bindings.glsl). Before a pass runs, the renderer binds the tables it
// declared and unbinds the others, so a shader of a pass that did not declare a table reads
// nothing from it (texelFetch of an unbound buffer texture returns 0): an undeclared use
// changes the image, which the image tests catch, instead of working by leftover state.
#pragma once

#include "frame/pass_graph.h"
#include "passes/bindings.h"
#include "passes/lighting_pass.h"
#include "passes/target_pool.h"

namespace gbr {

struct ImportedTable {
    const char* resource;
    unsigned unit;
};
inline constexpr ImportedTable kImportedTables[] = {
    {resource::kLights, binding::kUnitLightTable},
    {resource::kLightReach, binding::kUnitLightReachTable},
    {resource::kMaterials, binding::kUnitMaterialTable},
    {resource::kLightCells, binding::kUnitLightCells},
    {resource::kLightIndices, binding::kUnitLightIndices},
};

// Binds each of kImportedTables that `res`'s pass declared (or a version of it) at its unit,
// and unbinds the rest.
void bindDeclaredTables(const PassResources& res);

}  // namespace gbr
