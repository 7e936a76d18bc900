#include "scene/gltf_accessors.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

namespace gbr::gltf {
namespace {

int componentSize(int type) {
    switch (type) {
        case TINYGLTF_COMPONENT_TYPE_BYTE:
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
            return 1;
        case TINYGLTF_COMPONENT_TYPE_SHORT:
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
            return 2;
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
        case TINYGLTF_COMPONENT_TYPE_FLOAT:
            return 4;
        default:
            return 0;
    }
}

int componentCount(int type) {
    switch (type) {
        case TINYGLTF_TYPE_SCALAR:
            return 1;
        case TINYGLTF_TYPE_VEC2:
            return 2;
        case TINYGLTF_TYPE_VEC3:
            return 3;
        case TINYGLTF_TYPE_VEC4:
            return 4;
        default:
            return 0;  // matrices are never vertex attributes or indices
    }
}

const char* typeName(int type) {
    switch (type) {
        case TINYGLTF_TYPE_SCALAR:
            return "SCALAR";
        case TINYGLTF_TYPE_VEC2:
            return "VEC2";
        case TINYGLTF_TYPE_VEC3:
            return "VEC3";
        case TINYGLTF_TYPE_VEC4:
            return "VEC4";
        case TINYGLTF_TYPE_MAT2:
            return "MAT2";
        case TINYGLTF_TYPE_MAT3:
            return "MAT3";
        case TINYGLTF_TYPE_MAT4:
            return "MAT4";
        default:
            return "unknown";
    }
}

template <class T>
T load(const unsigned char* p) {
    T v;
    std::memcpy(&v, p, sizeof v);  // glTF is little-endian, as every platform gbr targets
    return v;
}

// glTF 2.0, "Animations"/"Meshes": the normalized-integer to float rules.
double readComponent(const unsigned char* p, int type, bool normalized) {
    switch (type) {
        case TINYGLTF_COMPONENT_TYPE_BYTE: {
            const double v = load<std::int8_t>(p);
            return normalized ? std::max(v / 127.0, -1.0) : v;
        }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: {
            const double v = load<std::uint8_t>(p);
            return normalized ? v / 255.0 : v;
        }
        case TINYGLTF_COMPONENT_TYPE_SHORT: {
            const double v = load<std::int16_t>(p);
            return normalized ? std::max(v / 32767.0, -1.0) : v;
        }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
            const double v = load<std::uint16_t>(p);
            return normalized ? v / 65535.0 : v;
        }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
            return load<std::uint32_t>(p);
        default:
            return load<float>(p);
    }
}

// Where the bytes of `count` elements of `element_size` bytes, `stride` apart, start.
struct ByteRange {
    const unsigned char* data = nullptr;  // nullptr: no buffer view, all zeros
    std::size_t stride = 0;
};

std::string neededText(std::size_t needed) {
    return needed == std::numeric_limits<std::size_t>::max() ? std::string("more than 2^64")
                                                             : std::to_string(needed);
}

// Checks bufferViews[view] against its buffer and returns its bytes.
Result<std::pair<const unsigned char*, std::size_t>> viewBytes(const Context& ctx, int view,
                                                               const std::string& where,
                                                               const std::string& user) {
    const auto& m = ctx.model;
    if (view < 0 || static_cast<std::size_t>(view) >= m.bufferViews.size())
        return std::unexpected(ctx.error(where, user + ": bufferView " + std::to_string(view) +
                                                    " does not exist (the file has " +
                                                    std::to_string(m.bufferViews.size()) + ")"));
    const auto& bv = m.bufferViews[static_cast<std::size_t>(view)];
    const std::string bv_name = indexed("bufferViews", static_cast<std::size_t>(view));
    if (bv.buffer < 0 || static_cast<std::size_t>(bv.buffer) >= m.buffers.size())
        return std::unexpected(ctx.error(where, user + ": " + bv_name + ": buffer " +
                                                    std::to_string(bv.buffer) + " does not exist"));
    const auto& buffer = m.buffers[static_cast<std::size_t>(bv.buffer)];
    const std::size_t size = buffer.data.size();
    if (bv.byteLength > size || bv.byteOffset > size - bv.byteLength) {
        std::size_t end = 0;
        if (__builtin_add_overflow(bv.byteOffset, bv.byteLength, &end))
            end = std::numeric_limits<std::size_t>::max();
        return std::unexpected(ctx.error(
            where, user + ": " + bv_name + ".byteOffset + byteLength = " + neededText(end) +
                       " exceeds " + indexed("buffers", static_cast<std::size_t>(bv.buffer)) +
                       ".byteLength " + std::to_string(size)));
    }
    return std::pair{buffer.data.data() + bv.byteOffset, bv.byteLength};
}

// Checks that [offset, offset + (count-1)*stride + element) lies inside `length` bytes.
bool fits(std::size_t offset, std::size_t count, std::size_t stride, std::size_t element,
          std::size_t length, std::size_t* needed) {
    std::size_t span = 0;
    const bool overflow = __builtin_mul_overflow(count - 1, stride, &span) ||
                          __builtin_add_overflow(span, element, &span) ||
                          __builtin_add_overflow(span, offset, &span);
    *needed = overflow ? std::numeric_limits<std::size_t>::max() : span;
    return !overflow && span <= length;
}

struct Checked {
    const tinygltf::Accessor* accessor = nullptr;
    std::string name;  // "accessors[N] (SEMANTIC)"
    int components = 0;
    int component_size = 0;
    ByteRange bytes;
};

Result<Checked> checkAccessor(const Context& ctx, int index, const std::string& where,
                              const std::string& semantic) {
    const auto& m = ctx.model;
    std::string name = "accessor " + std::to_string(index) + " (" + semantic + ")";
    if (index < 0 || static_cast<std::size_t>(index) >= m.accessors.size())
        return std::unexpected(ctx.error(where, name + " does not exist (the file has " +
                                                    std::to_string(m.accessors.size()) +
                                                    " accessors)"));
    const auto& a = m.accessors[static_cast<std::size_t>(index)];
    name = indexed("accessors", static_cast<std::size_t>(index)) + " (" + semantic + ")";
    Checked c{&a, name, componentCount(a.type), componentSize(a.componentType), {}};
    if (c.component_size == 0)
        return std::unexpected(
            ctx.error(where, name + ": invalid componentType " + std::to_string(a.componentType)));
    if (c.components == 0)
        return std::unexpected(ctx.error(
            where, name + ": type " + typeName(a.type) + " cannot be a vertex attribute or index"));
    if (a.count == 0) return std::unexpected(ctx.error(where, name + ": count is 0"));
    const std::size_t element = static_cast<std::size_t>(c.components * c.component_size);

    if (a.bufferView < 0) {
        if (a.count > kMaxUnbackedElements)
            return std::unexpected(ctx.error(where, name + ": count " + std::to_string(a.count) +
                                                        " without a bufferView is absurd (limit " +
                                                        std::to_string(kMaxUnbackedElements) +
                                                        ")"));
        return c;  // all zeros, then sparse values (glTF 2.0 "Sparse Accessors")
    }
    auto view = viewBytes(ctx, a.bufferView, where, name);
    if (!view) return std::unexpected(view.error());
    const auto& bv = m.bufferViews[static_cast<std::size_t>(a.bufferView)];
    std::size_t stride = bv.byteStride == 0 ? element : bv.byteStride;
    if (stride < element || stride % static_cast<std::size_t>(c.component_size) != 0)
        return std::unexpected(ctx.error(
            where, name + ": " + indexed("bufferViews", static_cast<std::size_t>(a.bufferView)) +
                       ".byteStride " + std::to_string(bv.byteStride) +
                       " is smaller than the element (" + std::to_string(element) +
                       " bytes) or not a multiple of its component size"));
    if (a.byteOffset % static_cast<std::size_t>(c.component_size) != 0)
        return std::unexpected(ctx.error(where, name + ": byteOffset " +
                                                    std::to_string(a.byteOffset) +
                                                    " is not aligned to its component size"));
    std::size_t needed = 0;
    if (!fits(a.byteOffset, a.count, stride, element, view->second, &needed))
        return std::unexpected(ctx.error(
            where, name + ": byteOffset + (count-1)*stride + elementSize = " + neededText(needed) +
                       " exceeds " +
                       indexed("bufferViews", static_cast<std::size_t>(a.bufferView)) +
                       ".byteLength " + std::to_string(view->second) + " (count " +
                       std::to_string(a.count) + ", stride " + std::to_string(stride) + ")"));
    c.bytes = {view->first + a.byteOffset, stride};
    return c;
}

// Applies accessor.sparse to `out` (count * components values).
template <class T>
Result<void> applySparse(const Context& ctx, const Checked& c, const std::string& where,
                         std::vector<T>& out) {
    const auto& a = *c.accessor;
    const auto& sp = a.sparse;
    const std::string name = c.name + ".sparse";
    if (sp.count < 1 || static_cast<std::size_t>(sp.count) > a.count)
        return std::unexpected(ctx.error(where, name + ": count " + std::to_string(sp.count) +
                                                    " is outside [1, " + std::to_string(a.count) +
                                                    "]"));
    const std::size_t n = static_cast<std::size_t>(sp.count);
    const int index_size = componentSize(sp.indices.componentType);
    if (index_size == 0 || sp.indices.componentType == TINYGLTF_COMPONENT_TYPE_BYTE ||
        sp.indices.componentType == TINYGLTF_COMPONENT_TYPE_SHORT ||
        sp.indices.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT)
        return std::unexpected(ctx.error(where, name + ".indices: invalid componentType " +
                                                    std::to_string(sp.indices.componentType)));
    const std::size_t element = static_cast<std::size_t>(c.components * c.component_size);
    auto idx_view = viewBytes(ctx, sp.indices.bufferView, where, name + ".indices");
    if (!idx_view) return std::unexpected(idx_view.error());
    auto val_view = viewBytes(ctx, sp.values.bufferView, where, name + ".values");
    if (!val_view) return std::unexpected(val_view.error());
    std::size_t needed = 0;
    if (sp.indices.byteOffset < 0 ||
        !fits(static_cast<std::size_t>(sp.indices.byteOffset), n,
              static_cast<std::size_t>(index_size), static_cast<std::size_t>(index_size),
              idx_view->second, &needed))
        return std::unexpected(ctx.error(where, name + ".indices: byteOffset " +
                                                    std::to_string(sp.indices.byteOffset) +
                                                    " + count*size exceeds its bufferView (" +
                                                    std::to_string(idx_view->second) + " bytes)"));
    if (sp.values.byteOffset < 0 || !fits(static_cast<std::size_t>(sp.values.byteOffset), n,
                                          element, element, val_view->second, &needed))
        return std::unexpected(
            ctx.error(where, name + ".values: byteOffset " + std::to_string(sp.values.byteOffset) +
                                 " + count*elementSize exceeds its bufferView (" +
                                 std::to_string(val_view->second) + " bytes)"));
    const unsigned char* ip = idx_view->first + sp.indices.byteOffset;
    const unsigned char* vp = val_view->first + sp.values.byteOffset;
    for (std::size_t k = 0; k < n; ++k) {
        const auto target = static_cast<std::size_t>(readComponent(
            ip + k * static_cast<std::size_t>(index_size), sp.indices.componentType, false));
        if (target >= a.count)
            return std::unexpected(ctx.error(where, name + ".indices: entry " + std::to_string(k) +
                                                        " = " + std::to_string(target) +
                                                        " is not below the accessor count " +
                                                        std::to_string(a.count)));
        for (int comp = 0; comp < c.components; ++comp)
            out[target * static_cast<std::size_t>(c.components) + static_cast<std::size_t>(comp)] =
                static_cast<T>(readComponent(
                    vp + k * element + static_cast<std::size_t>(comp * c.component_size),
                    a.componentType, a.normalized));
    }
    return {};
}

}  // namespace

Result<FloatArray> readFloats(const Context& ctx, int accessor, const std::string& where,
                              const std::string& semantic, std::initializer_list<int> types) {
    auto checked = checkAccessor(ctx, accessor, where, semantic);
    if (!checked) return std::unexpected(checked.error());
    const Checked& c = *checked;
    const auto& a = *c.accessor;
    if (std::find(types.begin(), types.end(), a.type) == types.end()) {
        std::string allowed;
        for (int t : types) allowed += (allowed.empty() ? "" : " or ") + std::string(typeName(t));
        return std::unexpected(
            ctx.error(where, c.name + ": type " + typeName(a.type) + ", expected " + allowed));
    }
    FloatArray out{a.count, c.components, {}};
    out.values.assign(a.count * static_cast<std::size_t>(c.components), 0.0f);
    if (c.bytes.data) {
        for (std::size_t i = 0; i < a.count; ++i) {
            const unsigned char* p = c.bytes.data + i * c.bytes.stride;
            for (int comp = 0; comp < c.components; ++comp)
                out.values[i * static_cast<std::size_t>(c.components) +
                           static_cast<std::size_t>(comp)] =
                    static_cast<float>(
                        readComponent(p + comp * c.component_size, a.componentType, a.normalized));
        }
    }
    if (a.sparse.isSparse) {
        if (auto r = applySparse(ctx, c, where, out.values); !r) return std::unexpected(r.error());
    }
    for (std::size_t k = 0; k < out.values.size(); ++k) {
        if (!std::isfinite(out.values[k]))
            return std::unexpected(
                ctx.error(where, c.name + ": element " + std::to_string(k / c.components) + " is " +
                                     (std::isnan(out.values[k]) ? "NaN" : "infinite")));
    }
    return out;
}

Result<std::vector<std::uint32_t>> readIndices(const Context& ctx, int accessor,
                                               const std::string& where) {
    auto checked = checkAccessor(ctx, accessor, where, "indices");
    if (!checked) return std::unexpected(checked.error());
    const Checked& c = *checked;
    const auto& a = *c.accessor;
    const int ct = a.componentType;
    if (a.type != TINYGLTF_TYPE_SCALAR || (ct != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE &&
                                           ct != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
                                           ct != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT))
        return std::unexpected(ctx.error(
            where, c.name + ": indices must be SCALAR unsigned byte, short or int (type " +
                       typeName(a.type) + ", componentType " + std::to_string(ct) + ")"));
    std::vector<std::uint32_t> out(a.count, 0u);
    if (c.bytes.data) {
        for (std::size_t i = 0; i < a.count; ++i)
            out[i] = static_cast<std::uint32_t>(
                readComponent(c.bytes.data + i * c.bytes.stride, ct, false));
    }
    if (a.sparse.isSparse) {
        if (auto r = applySparse(ctx, c, where, out); !r) return std::unexpected(r.error());
    }
    return out;
}

}  // namespace gbr::gltf
