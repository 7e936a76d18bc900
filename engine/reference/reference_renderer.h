// The CPU double-precision reference render of SPEC 8: the independent yardstick the GL
// renderer's accuracy is measured against. No GL; same camera, geometry and shading rules as
// the GL path (docs/reference.md), one primary ray per pixel centre (or per sample position
// with ReferenceOptions::samples) through a BVH, and the toon outline from its own per-sample
// depths and normals by the GL pass's rule.
#pragma once

#include "image/image.h"
#include "scene/scene.h"
#include "util/error.h"

#include <glm/glm.hpp>

#include <limits>
#include <memory>

namespace gbr {

struct ReferenceOptions {
    double cutoff = 0.0;   // the light cutoff EPS of SPEC 4.4; 0 = exact
    int threads = 0;       // 0 = all cores
    bool progress = true;  // progress on stderr (shown only when stderr is a terminal)
    bool terms = true;     // also ambient.*, diffuse.*, specular.*, emission.* of the opaque hit
    bool ids = true;       // also object and primitive of the opaque hit, -1 on background
    bool surface = false;  // also N.X/Y/Z, P.X/Y/Z, Z and material of the opaque hit (SPEC 7)
    bool shadowed = false; // also shadowed.X: SPEC 7's count of occluded shadow-casting lights
    // N x N rays per pixel (1..kMaxSamples), through (i + (a + 0.5) / N, j + (b + 0.5) / N):
    // the pixel centres of an image N times larger, which is what the GL renderer rasterises
    // for --samples N (render/supersample.h). Colour, alpha and the terms are their mean; ids,
    // the surface channels and shadowed come from the centre sample a = b = N / 2.
    int samples = 1;
};

// One pixel in full double precision, before the conversion to float channels: what tests
// compare against analytic values, and what a user debugging one pixel wants to see.
struct ReferencePixel {
    glm::dvec3 color{0.0};  // final radiance (opaque + transparent, or background)
    double alpha = 0.0;     // 1 on opaque, 1 - prod(1 - alpha_i) over background
    glm::dvec3 ambient{0.0};   // the four terms of the opaque surface; 0 on background
    glm::dvec3 diffuse{0.0};
    glm::dvec3 specular{0.0};
    glm::dvec3 emission{0.0};
    int object = -1;        // Instance::object of the opaque surface, -1 on background
    int primitive = -1;     // its triangle index within the mesh, -1 on background
    int material = -1;      // its material index (as the GL dump's: the default is 0), -1 on background
    glm::dvec3 normal{0.0}; // its unit shading normal (facing the viewer when double-sided); 0 on background
    glm::dvec3 position{0.0};  // its world-space position; 0 on background
    double depth = std::numeric_limits<double>::infinity();  // linear view depth; +inf on background
    // SPEC 7: the shadow-casting lights that reach the opaque surface (I_e > 0) but are
    // occluded there (V < 0.5); 0 on background.
    int shadowed = 0;
    // Of its N x N samples, how many took the toon outline's colour (SPEC 4.2: the GL
    // pass's rule on the reference's own distances and normals, reference/outline.h); their
    // terms stay those of the surface.
    int outline_samples = 0;
};

// The prepared scene (BVH, camera, lights); build once, then trace pixels or whole images.
// Borrows `scene`, which must outlive it. Move-only.
class ReferenceRenderer {
public:
    // Fails with BadInput when the scene is not renderable (camera, indices, textures,
    // image size, cutoff).
    static Result<ReferenceRenderer> make(const Scene& scene, const ReferenceOptions& options);
    ReferenceRenderer(ReferenceRenderer&&) noexcept;
    ReferenceRenderer& operator=(ReferenceRenderer&&) noexcept;
    ~ReferenceRenderer();

    // Pixel (i, j): column i, row j from the top (resolved from its samples).
    ReferencePixel pixel(int i, int j) const;
    // Every pixel, on options.threads threads, with progress on stderr. Fails (Runtime) only
    // when memory runs out.
    Result<ChannelImage> render() const;
    // Seconds spent building the BVH in make(), and its size, for --verbose and stats.
    double bvhBuildSeconds() const;
    std::size_t bvhTriangles() const;

private:
    struct State;
    explicit ReferenceRenderer(std::unique_ptr<State> state);
    std::unique_ptr<State> state_;
};

// ReferenceRenderer::make(scene, options) then render(). Channels, in this order: R, G, B, A;
// with `surface` N.X/Y/Z, P.X/Y/Z, Z; with `terms` ambient.R/G/B, diffuse.R/G/B, specular.R/G/B,
// emission.R/G/B; with `surface` material; with `ids` object, primitive; with `shadowed`
// shadowed.X. Size Scene::image. Attributes: "gbr.renderer" = "reference",
// "gbr.scene" = Scene::source, "gbr.cutoff". Fails with BadInput when the scene is not
// renderable (camera, indices, textures), with Runtime when memory runs out.
Result<ChannelImage> renderReference(const Scene& scene, const ReferenceOptions& options = {});

}  // namespace gbr
