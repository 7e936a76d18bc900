// Per-vertex tangents from UVs, for normal maps of meshes that store none.
#pragma once

#include "scene/scene.h"

namespace gbr::gltf {

// Accumulates each triangle's UV-derived tangent and bitangent (area weighted) on its
// vertices, then Gram-Schmidt orthogonalises against the normal; w = +-1 is the handedness
// (bitangent = w * cross(normal, tangent), pointing up the image, i.e. towards decreasing v,
// as glTF's normal maps expect). Vertices whose UVs are degenerate get any unit
// vector perpendicular to the normal. Normals must already be unit length.
void computeTangents(Mesh& mesh, int texcoord);

}  // namespace gbr::gltf
