#include "frame/scene_box.h"

namespace gbr {

SceneBox sceneBox(const Scene& scene) {
    SceneBox box;
    for (const Instance& instance : scene.instances)
        for (const Vertex& v : scene.meshes[std::size_t(instance.mesh)].vertices) {
            const glm::dvec3 p = glm::dvec3(instance.transform * glm::dvec4(glm::dvec3(v.position), 1.0));
            box.min = box.empty ? p : glm::min(box.min, p);
            box.max = box.empty ? p : glm::max(box.max, p);
            box.empty = false;
        }
    return box;
}

}  // namespace gbr
