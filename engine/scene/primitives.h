// Built-in unit primitives of SPEC 2, centred at the origin, counter-clockwise front faces,
// outward unit normals, UVs in [0,1].
#pragma once

#include "scene/scene.h"

#include <optional>
#include <string_view>

namespace gbr {

enum class PrimitiveKind { Plane, Cube, Sphere, Cylinder, Torus };

std::optional<PrimitiveKind> primitiveFromName(std::string_view name);
int defaultSegments(PrimitiveKind kind);
// `segments` >= 3 (sphere, cylinder, torus: around the axis; plane: subdivisions per side >= 1).
Mesh makePrimitive(PrimitiveKind kind, int segments);

}  // namespace gbr
