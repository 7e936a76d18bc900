// Bounds-checked decoding of glTF accessors (plain, strided, sparse) into flat arrays.
//
// Every byte read is checked against its accessor, buffer view and buffer before anything is
// allocated, so a hostile count or offset ends in a message naming `accessors[N]`.
#pragma once

#include "scene/gltf_context.h"

#include <glm/glm.hpp>

#include <cstdint>
#include <initializer_list>
#include <string>
#include <vector>

namespace gbr::gltf {

// `count` elements of `components` floats each, integers already converted (normalized ones
// to [0,1] or [-1,1] as glTF defines, the others to their value).
struct FloatArray {
    std::size_t count = 0;
    int components = 0;
    std::vector<float> values;

    // Element i widened to a vec4; missing components are 0, a missing w is `w`.
    glm::vec4 get(std::size_t i, float w = 0.0f) const {
        glm::vec4 v(0.0f, 0.0f, 0.0f, w);
        for (int c = 0; c < components; ++c) v[c] = values[i * components + c];
        return v;
    }
};

// Accessors without a bufferView (all zeros, then their sparse values) with more elements than
// this are refused: such a count cannot be checked against any data, so a 300-byte file could
// otherwise ask for anything up to the limit (2^25 POSITIONs took 5 GB and a minute). A
// million elements, some 90 MB once decoded, is beyond what such accessors are used for
// (sparse morph targets of modest meshes).
inline constexpr std::size_t kMaxUnbackedElements = std::size_t{1} << 20;

// Reads a float attribute. `where` names the user ("meshes[0].primitives[1]"), `semantic` the
// attribute ("POSITION"); `types` lists the allowed TINYGLTF_TYPE_* values. Non-finite values
// are errors.
Result<FloatArray> readFloats(const Context& ctx, int accessor, const std::string& where,
                              const std::string& semantic, std::initializer_list<int> types);

// Reads an index accessor (SCALAR, unsigned byte/short/int). Range against the vertex count is
// the caller's check.
Result<std::vector<std::uint32_t>> readIndices(const Context& ctx, int accessor,
                                               const std::string& where);

}  // namespace gbr::gltf
