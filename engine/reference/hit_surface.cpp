#include "reference/hit_surface.h"

#include "reference/texture_sampling.h"

#include <algorithm>
#include <cmath>

namespace gbr::reference {

namespace {

// The three vertices of a hit triangle and its barycentric weights.
struct Corners {
    const Vertex* v[3];
    double w[3];
};

Corners cornersOf(const Mesh& mesh, std::uint32_t triangle, const BvhHit& hit) {
    const std::uint32_t* idx = &mesh.indices[3 * std::size_t(triangle)];
    return Corners{{&mesh.vertices[idx[0]], &mesh.vertices[idx[1]], &mesh.vertices[idx[2]]},
                   {1.0 - hit.u - hit.v, hit.u, hit.v}};
}

template <class Get>
auto interpolate(const Corners& c, Get get) {
    return get(*c.v[0]) * c.w[0] + get(*c.v[1]) * c.w[1] + get(*c.v[2]) * c.w[2];
}

glm::dvec3 geometricNormal(const BvhTriangle& tri, double det_sign) {
    return glm::cross(tri.v1 - tri.v0, tri.v2 - tri.v0) * det_sign;
}

bool frontFacing(const BvhTriangle& tri, double det_sign, const glm::dvec3& dir) {
    return glm::dot(geometricNormal(tri, det_sign), dir) < 0.0;
}

// Base colour and alpha before the vertex colour: material x base texture.
glm::dvec4 materialColor(const Scene& scene, const Material& m, const Corners& c) {
    glm::dvec4 color(m.color, m.opacity);
    if (m.base_texture.valid()) {
        const bool second = m.base_texture.texcoord == 1;
        glm::dvec2 uv = interpolate(c, [second](const Vertex& v) {
            return glm::dvec2(second ? v.uv1 : v.uv0);
        });
        // KHR_texture_transform, applied to the interpolated UV as the fragment shader does.
        if (m.base_texture.has_uv_transform())
            uv = glm::dvec2(m.base_texture.uv_transform() * glm::dvec3(uv, 1.0));
        color *= sampleBilinear(scene.textures[m.base_texture.texture], uv);
    }
    return color;
}

// The UV a texture reference samples at, with its KHR_texture_transform, as the fragment
// shader computes it.
glm::dvec2 textureUv(const TextureRef& ref, const Corners& c) {
    const bool second = ref.texcoord == 1;
    glm::dvec2 uv = interpolate(c, [second](const Vertex& v) { return glm::dvec2(second ? v.uv1 : v.uv0); });
    if (ref.has_uv_transform()) uv = glm::dvec2(ref.uv_transform() * glm::dvec3(uv, 1.0));
    return uv;
}

// Emission x emissive texture (surface.glsl: surfaceEmission).
glm::dvec3 surfaceEmission(const Scene& scene, const Material& m, const Corners& c) {
    glm::dvec3 emission = m.emission;
    if (m.emissive_texture.valid())
        emission *= glm::dvec3(sampleBilinear(scene.textures[m.emissive_texture.texture],
                                              textureUv(m.emissive_texture, c)));
    return emission;
}

// glTF metallic and roughness: the factors x the metallicRoughness texture's blue and green
// (surface.glsl: surfaceMetallicRoughness).
glm::dvec2 surfaceMetallicRoughness(const Scene& scene, const Material& m, const Corners& c) {
    glm::dvec2 mr(m.metallic, m.roughness);
    if (m.metallic_roughness_texture.valid()) {
        const glm::dvec4 t = sampleBilinear(scene.textures[m.metallic_roughness_texture.texture],
                                            textureUv(m.metallic_roughness_texture, c));
        mr *= glm::dvec2(t.b, t.g);
    }
    return glm::clamp(mr, 0.0, 1.0);
}

// The tangent-space normal map applied to unit normal n (surface.glsl: applyNormalMap).
glm::dvec3 applyNormalMap(const Scene& scene, const InstanceFrame& frame, const Corners& c,
                          const glm::dvec3& n) {
    const Material& m = *frame.material;
    if (!m.normal_texture.valid()) return n;
    const glm::dmat3 model(frame.transform);  // tangents follow the surface
    const glm::dvec4 tangent = interpolate(c, [](const Vertex& v) { return glm::dvec4(v.tangent); });
    glm::dvec3 t = model * glm::dvec3(tangent);
    t -= glm::dot(t, n) * n;  // Gram-Schmidt against n
    const double t2 = glm::dot(t, t);
    if (!(t2 >= kMinSquaredLength) || !std::isfinite(t2)) return n;  // zero, NaN or infinite
    t = glm::normalize(t);
    const glm::dvec3 b = (tangent.w * frame.det_sign < 0.0 ? -1.0 : 1.0) * glm::cross(n, t);
    glm::dvec3 mapped = glm::dvec3(sampleBilinear(scene.textures[m.normal_texture.texture],
                                                  textureUv(m.normal_texture, c))) * 2.0 - 1.0;
    mapped.x *= m.normal_scale;
    mapped.y *= m.normal_scale;
    const glm::dvec3 perturbed = t * mapped.x + b * mapped.y + n * mapped.z;
    const double p2 = glm::dot(perturbed, perturbed);
    return p2 < kMinSquaredLength ? n : perturbed / std::sqrt(p2);
}

// C_dif in rgb, alpha in a.
glm::dvec4 surfaceColor(const SceneGeometry& geometry, const InstanceFrame& frame,
                        const Corners& c) {
    glm::dvec4 color = materialColor(*geometry.scene, *frame.material, c);
    if (frame.mesh->has_vertex_colors)
        color *= interpolate(c, [](const Vertex& v) { return glm::dvec4(v.color); });
    return color;
}

}  // namespace

HitKind classifyHit(const SceneGeometry& geometry, const CameraRays& camera, const Ray& ray,
                    const BvhHit& hit) {
    const BvhTriangle& tri = geometry.bvh.triangles()[hit.primitive];
    const InstanceFrame& frame = geometry.instances[tri.instance];
    const Material& m = *frame.material;
    if (!m.double_sided && !frontFacing(tri, frame.det_sign, ray.direction))
        return HitKind::Ignored;
    const double depth = camera.viewDepth(ray.origin + ray.direction * hit.t);
    if (depth < camera.nearPlane() || depth > camera.farPlane()) return HitKind::Ignored;
    if (m.alpha_mode == AlphaMode::Mask) {
        const Corners c = cornersOf(*frame.mesh, tri.triangle, hit);
        if (surfaceColor(geometry, frame, c).a < m.alpha_cutoff) return HitKind::Ignored;
    }
    return m.transparent() ? HitKind::Transparent : HitKind::Opaque;
}

bool blocksLight(const SceneGeometry& geometry, const BvhHit& hit) {
    const BvhTriangle& tri = geometry.bvh.triangles()[hit.primitive];
    const InstanceFrame& frame = geometry.instances[tri.instance];
    const Material& m = *frame.material;
    if (m.transparent()) return false;
    if (m.alpha_mode != AlphaMode::Mask) return true;
    return surfaceColor(geometry, frame, cornersOf(*frame.mesh, tri.triangle, hit)).a >= m.alpha_cutoff;
}

SurfacePoint surfaceAt(const SceneGeometry& geometry, const CameraRays& camera,
                       const BvhHit& hit) {
    const BvhTriangle& tri = geometry.bvh.triangles()[hit.primitive];
    const InstanceFrame& frame = geometry.instances[tri.instance];
    const Corners c = cornersOf(*frame.mesh, tri.triangle, hit);

    SurfacePoint out;
    out.instance = tri.instance;
    out.triangle = tri.triangle;
    Surface& s = out.surface;
    s.material = frame.material;
    // On the triangle's plane rather than origin + t dir: what the rasterizer interpolates.
    s.position = tri.v0 * c.w[0] + tri.v1 * c.w[1] + tri.v2 * c.w[2];
    s.to_eye = camera.toEye(s.position);

    // Vertex normals through the inverse-transpose, interpolated, then normalised; falling
    // back to the geometric normal and then to the eye direction (4.3).
    glm::dvec3 n = interpolate(c, [&frame](const Vertex& v) {
        return frame.normal_matrix * glm::dvec3(v.normal);
    });
    double n2 = glm::dot(n, n);
    if (!(n2 >= kMinSquaredLength) || !std::isfinite(n2)) {
        n = geometricNormal(tri, frame.det_sign);
        n2 = glm::dot(n, n);
    }
    s.normal = n2 >= kMinSquaredLength && std::isfinite(n2) ? n / std::sqrt(n2) : s.to_eye;
    s.normal = applyNormalMap(*geometry.scene, frame, c, s.normal);
    if (frame.material->double_sided && glm::dot(s.normal, s.to_eye) < 0.0) s.normal = -s.normal;

    const glm::dvec4 color = surfaceColor(geometry, frame, c);
    s.diffuse_color = glm::dvec3(color);
    s.emission = surfaceEmission(*geometry.scene, *frame.material, c);
    s.metallic_roughness = surfaceMetallicRoughness(*geometry.scene, *frame.material, c);
    out.alpha = std::clamp(color.a, 0.0, 1.0);
    return out;
}

}  // namespace gbr::reference
