#include "gl/object.h"

#include <array>

namespace gbr::gl {

std::atomic<long>& liveObjectCounter(ObjectKind kind) {
    static std::array<std::atomic<long>, std::size_t(ObjectKind::Count)> counters{};
    return counters[std::size_t(kind)];
}

long liveObjectsTotal() {
    long total = 0;
    for (int k = 0; k < int(ObjectKind::Count); ++k) total += liveObjects(ObjectKind(k));
    return total;
}

const char* objectKindName(ObjectKind kind) {
    switch (kind) {
        case ObjectKind::Buffer: return "buffer";
        case ObjectKind::Texture: return "texture";
        case ObjectKind::Framebuffer: return "framebuffer";
        case ObjectKind::Program: return "program";
        case ObjectKind::VertexArray: return "vertex array";
        case ObjectKind::Count: break;
    }
    return "?";
}

}  // namespace gbr::gl
