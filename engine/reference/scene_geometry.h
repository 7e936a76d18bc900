// The scene as the reference renderer's rays see it: every instance's triangles in world
// space in one BVH, plus what each instance needs to turn a hit back into a surface.
#pragma once

#include "reference/bvh.h"
#include "scene/scene.h"
#include "util/error.h"

#include <glm/glm.hpp>

#include <vector>

namespace gbr::reference {

struct InstanceFrame {
    const Mesh* mesh = nullptr;
    const Material* material = nullptr;  // resolved: override, mesh's own, or the default
    glm::dmat4 transform{1.0};
    glm::dmat3 normal_matrix{1.0};  // inverse-transpose of the upper 3x3 of transform
    double det_sign = 1.0;          // sign(det(transform)): a mirroring transform flips winding
    int object = 0;
};

struct SceneGeometry {
    const Scene* scene = nullptr;  // borrowed; must outlive this
    std::vector<InstanceFrame> instances;  // parallel to Scene::instances
    Bvh bvh;
    bool has_transparent = false;  // some instance's material is transparent()
};

// Validates what the reference relies on (mesh, material and texture indices, vertex indices,
// texture sizes, toon bands) and builds the BVH. Errors are BadInput and name the element.
Result<SceneGeometry> buildSceneGeometry(const Scene& scene);

}  // namespace gbr::reference
