// The in-memory scene: what every loader produces and every renderer consumes.
//
// Plain data, no GL. Units: metres, linear RGB, right-handed, y up (SPEC section 2).
// World-space quantities are double so that scenes far from the origin keep their precision
// until the renderer makes them camera-relative; mesh-local vertex data is float.
#pragma once

#include "image/max_image_side.h"
#include "image/tonemap_kind.h"
#include "util/light_kinds.h"

#include <glm/glm.hpp>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace gbr {

struct Outline {
    double width_px = 1.0;
    glm::dvec3 color{0.0};
};

struct ImageSettings {
    int width = 960;
    int height = 540;
    glm::dvec3 background{0.0};
    Tonemap tonemap = Tonemap::Clamp;
    double exposure = 1.0;
    std::optional<Outline> outline;  // toon outline (SPEC 4.2), absent = no outline pass
};

enum class Projection { Perspective, Orthographic };

// The camera is stored as an eye position plus a unit forward vector; `target` and
// `direction` of the scene file both reduce to this.
struct Camera {
    glm::dvec3 position{0.0, 2.0, 6.0};
    glm::dvec3 forward{0.0, -2.0 / std::sqrt(40.0), -6.0 / std::sqrt(40.0)};  // towards (0,0,0)
    glm::dvec3 up{0.0, 1.0, 0.0};
    Projection projection = Projection::Perspective;
    double fov_y_deg = 60.0;        // perspective
    double ortho_half_height = 1.0; // orthographic: half the view height in metres (glTF ymag)
    double near = 0.1;
    double far = 1000.0;            // may be +infinity
};

// A camera the file defines, for `--camera NAME|INDEX` (scene/camera_choice.h).
struct SceneCamera {
    std::string name;  // glTF: the camera's name, else the name of the node placing it; may be ""
    int index = 0;     // glTF: its index in `cameras`; a scene file's one camera: 0
    Camera camera;     // placed by its node's world transform
    std::optional<double> aspect;  // width / height the camera asks for (glTF aspectRatio, xmag/ymag)
};

enum class ShadingModel { Phong, Toon };
enum class AlphaMode { Opaque, Mask, Blend };

// glTF sampler state, kept as GL enum values so a texture's sampler maps 1:1.
struct Sampler {
    int mag_filter = 0x2601;  // GL_LINEAR
    int min_filter = 0x2703;  // GL_LINEAR_MIPMAP_LINEAR
    int wrap_s = 0x2901;      // GL_REPEAT
    int wrap_t = 0x2901;
};

// A decoded image: 8-bit RGBA, rows top to bottom as stored in the file.
struct Texture {
    std::string name;     // file name or glTF element, for messages and GL labels
    int width = 0;
    int height = 0;
    std::vector<std::uint8_t> rgba8;  // width * height * 4
    bool srgb = true;     // colour data (decoded to linear when sampled); false for data maps
    Sampler sampler;
};

// A reference to a texture from a material; index into Scene::textures, -1 = none.
struct TextureRef {
    int texture = -1;
    int texcoord = 0;  // which UV set (TEXCOORD_0 or _1)
    // KHR_texture_transform: uv' = T(offset) * R(rotation) * S(scale) * uv, applied to the
    // chosen UV set before sampling. Identity unless the glTF says otherwise.
    glm::dvec2 uv_offset{0.0};
    double uv_rotation = 0.0;  // radians, counter-clockwise in UV space as glTF defines it
    glm::dvec2 uv_scale{1.0};
    bool valid() const { return texture >= 0; }
    bool has_uv_transform() const {
        return uv_offset != glm::dvec2(0.0) || uv_rotation != 0.0 || uv_scale != glm::dvec2(1.0);
    }
    // The 3x3 matrix (column-major, as GLSL's mat3) to multiply vec3(uv, 1) with.
    glm::dmat3 uv_transform() const {
        const double c = std::cos(uv_rotation), s = std::sin(uv_rotation);
        // Columns of T * R * S with R = [[c, s], [-s, c]] in glTF's row notation.
        return glm::dmat3(glm::dvec3(c * uv_scale.x, -s * uv_scale.x, 0.0),
                          glm::dvec3(s * uv_scale.y, c * uv_scale.y, 0.0),
                          glm::dvec3(uv_offset, 1.0));
    }
};

struct Material {
    std::string name;
    glm::dvec3 color{0.8};
    glm::dvec3 specular_color{1.0};
    double k_ambient = 0.1;
    double k_diffuse = 0.6;
    double k_specular = 0.3;
    double shininess = 12.0;
    glm::dvec3 emission{0.0};
    double opacity = 1.0;
    bool double_sided = false;
    ShadingModel model = ShadingModel::Phong;
    int toon_bands = 4;
    TextureRef base_texture;       // multiplies `color` (sRGB)
    // glTF extras
    TextureRef normal_texture;     // tangent-space normal map (linear)
    double normal_scale = 1.0;
    TextureRef emissive_texture;   // multiplies `emission` (sRGB)
    AlphaMode alpha_mode = AlphaMode::Opaque;  // opacity < 1 in a scene file means Blend
    double alpha_cutoff = 0.5;
    // glTF metallic-roughness factors. The Phong terms above were derived from them
    // (docs/gltf.md), times the mean of `metallic_roughness_texture` when there is one: what
    // stands for the material as a whole. Where that texture is present the renderers sample
    // it per pixel instead (B metallic, G roughness, linear, times these factors) and derive
    // the terms there with the same rule (scene/metallic_roughness.h) from the pixel's C_dif.
    // Scene-file materials keep the defaults and no texture.
    double metallic = 0.0;
    double roughness = 1.0;
    TextureRef metallic_roughness_texture;

    bool transparent() const { return alpha_mode == AlphaMode::Blend || opacity < 1.0; }
};

// The material of an object that names none (SPEC 2's defaults): what scene files, glTF
// primitives without a material and the reference's out-of-range indices get.
inline const Material& defaultMaterial() {
    static const Material material = [] {
        Material m;
        m.name = "default";
        return m;
    }();
    return material;
}

// SPEC 4.5: how a light casts shadows. Plain data in the light record; the reference traces
// exact shadow rays for every light with `casts` set; map_size, filter and pcf_taps are what
// the GL shadow maps will use (docs/shadows.md).
enum class ShadowFilter : std::uint8_t { Hard, Pcf };
struct LightShadow {
    bool casts = false;
    int map_size = 2048;  // texels per side: a power of two in [kMinShadowMapSize, kMaxShadowMapSize]
    ShadowFilter filter = ShadowFilter::Hard;
    int pcf_taps = 3;     // odd, in [1, kMaxPcfTaps]: pcf filters pcf_taps x pcf_taps comparisons
};
inline constexpr int kMinShadowMapSize = 64;
inline constexpr int kMaxShadowMapSize = 8192;
inline constexpr int kMaxPcfTaps = 9;

struct Light {
    LightType type = LightType::Point;
    glm::dvec3 position{0.0};     // point, spot
    glm::dvec3 direction{0.0, -1.0, 0.0};  // directional, spot: direction of travel (normalised)
    glm::dvec3 intensity{1.0};
    glm::dvec3 attenuation{1.0, 0.0, 1.0};  // (a, b, c); a kind's default: LightKind::default_attenuation
    std::optional<double> range;  // SPEC 4.1 window; absent = none
    double cutoff_deg = 30.0;     // spot
    double exponent = 1.0;        // spot, used when inner_deg is absent
    std::optional<double> inner_deg;  // spot: glTF smooth cone
    LightShadow shadow;           // SPEC 4.5; only kinds with LightKind::shadows
};

// A `generate` entry of the scene file (SPEC 2), kept beside the lights it expanded to so
// that a benchmark can regenerate it at any count (scene/light_generator.h expands it).
struct LightGenerator {
    // Every field of `prototype` except position and intensity is copied to each light
    // (range and attenuation too, unless range_density / relative_attenuation replace them).
    Light prototype;
    std::size_t count = 0;
    std::uint64_t seed = 0;
    glm::dvec3 box_min{0.0};
    glm::dvec3 box_max{0.0};
    // Per-channel RGB in [intensity_min, intensity_max], or, with `hsv`, hue (degrees),
    // saturation and value in [hsv_min, hsv_max] converted to RGB (saturated colours).
    bool hsv = false;
    glm::dvec3 intensity_min{1.0};  // equal to intensity_max for one fixed colour
    glm::dvec3 intensity_max{1.0};
    // `"range": {"lights_per_point": N, "floor_y": Y}`: the range is solved from the count
    // so that on average N of these lights reach a point of the plane y = Y.
    struct RangeDensity {
        double lights_per_point = 32.0;
        double floor_y = 0.0;
    };
    std::optional<RangeDensity> range_density;
    // `"attenuation": {"relative_to_range": [a, b, c]}`: D(d) = a + b (d/range) + c (d/range)^2.
    std::optional<glm::dvec3> relative_attenuation;
    std::size_t first_light = 0;  // its lights are Scene::lights[first_light, + count)
    std::size_t count_in_file = 0;  // the count as written: rescaling keeps these proportions
};

// `animation.light_orbits` (SPEC 13): every point and spot light circles its position in a
// horizontal plane (lighting/light_animation.h draws each light's period, phase and sense
// from the seed). The defaults are the viewer's, for a scene that has no animation.
struct LightOrbits {
    double radius = 0.5;     // metres from the light's position
    double period_s = 8.0;   // mean time of one revolution; each light's is in [0.75, 1.25] x
    std::uint64_t seed = 0;
};

struct Vertex {
    glm::vec3 position{0.0f};
    glm::vec3 normal{0.0f};
    glm::vec4 tangent{0.0f};  // xyz tangent, w handedness; all zero = none
    glm::vec2 uv0{0.0f};
    glm::vec2 uv1{0.0f};
    glm::vec4 color{1.0f};    // COLOR_0, linear
};

// One triangle list with one material. Indices are validated: every index < vertices.size().
struct Mesh {
    std::string name;  // "sphere", or "model.glb: meshes[2].primitives[0]"
    std::vector<Vertex> vertices;
    std::vector<std::uint32_t> indices;  // 3 per triangle
    int material = -1;                  // index into Scene::materials; -1 = default material
    bool has_tangents = false;
    bool has_vertex_colors = false;
    std::size_t triangle_count() const { return indices.size() / 3; }
};

// A placed mesh. `object` is the index of the scene-file object (or glTF node) it came from,
// reported in the `object` channel of dumps; several instances may share one object.
struct Instance {
    int mesh = 0;
    glm::dmat4 transform{1.0};
    int material_override = -1;  // scene-file `material` on a glTF mesh; -1 = keep mesh's own
    int object = 0;

    int material(const std::vector<Mesh>& meshes) const {
        return material_override >= 0 ? material_override : meshes[mesh].material;
    }
};

struct Scene {
    std::string source;  // the file it came from, "" for built-in scenes
    ImageSettings image;
    Camera camera;
    glm::dvec3 ambient{0.0};
    // I_env, the radiance of a uniform environment that metals reflect through their base
    // colour (m I_env C_dif, in the ambient term): the default rig's kDefaultRigEnvironment,
    // 0 everywhere else (a scene file has no way to set it; docs/gltf.md).
    double environment = 0.0;
    std::vector<Material> materials;  // materials[0] is always the default material
    std::vector<Light> lights;        // generators already expanded
    std::vector<LightGenerator> generators;  // the `generate` entries behind some of `lights`
    // The scene file's `animation.light_orbits`; absent: the lights stand still (a still render
    // and the benchmark always use `lights` as written, docs/scene-format.md).
    std::optional<LightOrbits> light_orbits;
    std::vector<Mesh> meshes;
    std::vector<Instance> instances;
    std::vector<Texture> textures;
    std::vector<std::string> warnings;  // non-fatal problems found while loading, shown once each
    std::vector<std::string> notes;     // decisions taken for the user, shown with --verbose

    // What `--camera` chooses from (scene/camera_choice.h). A glTF scene lists every camera a
    // node places (the lowest index is Scene::camera); a scene file lists none, its `camera`
    // being the only one.
    std::vector<SceneCamera> cameras;
    int active_camera = -1;       // Scene::camera is cameras[active_camera]; -1: it is not one of them
    bool framing_camera = false;  // Scene::camera is the framing camera (scene/framing.h)
    bool default_lights = false;  // lights and ambient are the default rig (scene/default_rig.h),
                                  // which follows the camera when another is chosen
};

// Limits of SPEC section 11 (kMaxImageSide: image/max_image_side.h).
inline constexpr std::size_t kMaxLights = 1u << 20;
// --samples N (N x N per pixel): 256 samples per pixel at most, the reference already takes
// hundreds of times longer there.
inline constexpr int kMaxSamples = 16;

}  // namespace gbr
