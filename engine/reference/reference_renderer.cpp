#include "reference/reference_renderer.h"

#include "image/channel_names.h"
#include "reference/camera_rays.h"
#include "reference/hit_surface.h"
#include "reference/message.h"
#include "reference/outline.h"
#include "reference/scene_geometry.h"
#include "reference/shading.h"
#include "reference/shadow_rays.h"
#include "util/progress.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <new>
#include <optional>
#include <system_error>
#include <thread>
#include <vector>

namespace gbr {

using namespace reference;

namespace {

struct TransparentHit {
    BvhHit hit;
    std::uint32_t instance = 0;
};

// Two hits on coplanar triangles of one instance at the same distance are one surface seen
// through a shared edge (Möller–Trumbore's inclusive edges may report both, where the
// rasterizer's fill rule draws one): keep only the first.
bool sameSurface(const Bvh& bvh, const TransparentHit& a, const TransparentHit& b) {
    if (a.instance != b.instance || !sameDistance(a.hit.t, b.hit.t)) return false;
    auto unitNormal = [&bvh](const BvhHit& h) {
        const BvhTriangle& t = bvh.triangles()[h.primitive];
        return glm::normalize(glm::cross(t.v1 - t.v0, t.v2 - t.v0));
    };
    return glm::dot(unitNormal(a.hit), unitNormal(b.hit)) > 1.0 - 1e-9;
}

// A transparent surface must lie more than SPEC 4.1's position precision, kOnThePoint (1 + t),
// in front of the opaque hit to be seen; the GL transparency pass pushes its surfaces back by
// the same share of the depth (kCoplanarDepthOffsetUnits, 8 x 2^-23 = 9.5e-7). Closer than
// that (a glass box resting on the floor) both sides put it behind, at every pixel, where the
// last bits of each depth used to decide (docs/accuracy.md, "Coplanar hits").
bool hiddenByOpaque(double t, double t_opaque) {
    return t >= t_opaque - kOnThePoint * (1.0 + t_opaque);
}

class PixelTracer {
public:
    PixelTracer(const SceneGeometry& geometry, const CameraRays& camera,
                const ShadingScene& shading)
        : geometry_(geometry), camera_(camera), shading_(shading) {}

    ReferencePixel trace(int i, int j, std::vector<TransparentHit>& scratch) const {
        const Ray ray = camera_.ray(i, j);
        const double t_min = camera_.tMin(ray);
        const double t_max = camera_.tMax(ray);
        ReferencePixel out;
        out.color = geometry_.scene->image.background;
        const auto opaque = geometry_.bvh.nearestHit(ray, t_min, t_max, [&](const BvhHit& h) {
            return classifyHit(geometry_, camera_, ray, h) == HitKind::Opaque;
        });
        if (opaque) {
            const SurfacePoint p = surfaceAt(geometry_, camera_, *opaque);
            const LightingTerms terms =
                shadeAllLights(p.surface, shading_, ShadowRays(geometry_, opaque->primitive));
            out.color = finiteRadiance(totalRadiance(terms));
            out.ambient = terms.ambient;
            out.diffuse = terms.diffuse;
            out.specular = terms.specular;
            out.emission = terms.emission;
            out.alpha = 1.0;
            out.object = geometry_.instances[p.instance].object;
            out.primitive = int(p.triangle);
            out.material = std::max(0, geometry_.scene->instances[p.instance].material(geometry_.scene->meshes));
            out.normal = p.surface.normal;
            out.position = p.surface.position;
            out.depth = camera_.viewDepth(p.surface.position);
            out.shadowed = terms.shadowed;
        }
        if (geometry_.has_transparent) composite(ray, t_min, opaque ? opaque->t : t_max,
                                                 opaque.has_value(), out, scratch);
        return out;
    }

    // What the outline reads at sample (i, j): the opaque surface's view distance and shading
    // normal (the G-buffer's depth and normal), or the background (distance 0).
    OutlineSample outlineSample(int i, int j) const {
        const Ray ray = camera_.ray(i, j);
        const auto opaque = geometry_.bvh.nearestHit(ray, camera_.tMin(ray), camera_.tMax(ray),
                                                     [&](const BvhHit& h) {
            return classifyHit(geometry_, camera_, ray, h) == HitKind::Opaque;
        });
        if (!opaque) return {};
        const SurfacePoint p = surfaceAt(geometry_, camera_, *opaque);
        return {camera_.viewDepth(p.surface.position), p.surface.normal};
    }

private:
    // Transparent surfaces strictly in front of the opaque hit (the depth test), back to
    // front with "over", each lit by the same equations as an opaque surface; one within
    // position precision of the opaque hit is behind it (hiddenByOpaque).
    void composite(const Ray& ray, double t_min, double t_limit, bool limit_is_opaque,
                   ReferencePixel& out, std::vector<TransparentHit>& hits) const {
        hits.clear();
        geometry_.bvh.forEachHit(ray, t_min, t_limit, [&](const BvhHit& h) {
            if (limit_is_opaque && hiddenByOpaque(h.t, t_limit)) return;
            if (classifyHit(geometry_, camera_, ray, h) != HitKind::Transparent) return;
            hits.push_back({h, geometry_.bvh.triangles()[h.primitive].instance});
        });
        // Farthest first; ties broken by primitive so the order never depends on traversal.
        std::sort(hits.begin(), hits.end(), [](const TransparentHit& a, const TransparentHit& b) {
            return a.hit.t != b.hit.t ? a.hit.t > b.hit.t : a.hit.primitive < b.hit.primitive;
        });
        const TransparentHit* previous = nullptr;
        for (const TransparentHit& h : hits) {
            if (previous && sameSurface(geometry_.bvh, *previous, h)) continue;
            previous = &h;
            const SurfacePoint p = surfaceAt(geometry_, camera_, h.hit);
            // Transparent surfaces cast no shadow but receive them (SPEC 4.5).
            const glm::dvec3 c = finiteRadiance(
                totalRadiance(shadeAllLights(p.surface, shading_, ShadowRays(geometry_, h.hit.primitive))));
            out.color = p.alpha * c + (1.0 - p.alpha) * out.color;
            out.alpha = p.alpha + (1.0 - p.alpha) * out.alpha;
        }
    }

    const SceneGeometry& geometry_;
    const CameraRays& camera_;
    const ShadingScene& shading_;
};

// The output channels as flat arrays, written row by row from many threads (each pixel once).
struct ChannelSet {
    std::vector<ImageChannel> channels;
    std::size_t surface_first = 0;   // index of N.X (then P.X/Y/Z, Z), or 0 when absent
    std::size_t terms_first = 0;     // index of ambient.R, or 0 when absent
    std::size_t material_index = 0;  // index of material, or 0 when absent
    std::size_t ids_first = 0;       // index of object, or 0 when absent
    std::size_t shadowed_index = 0;  // index of shadowed.X, or 0 when absent

    ChannelSet(std::size_t pixels, const ReferenceOptions& options) {
        auto add = [&](std::string name) {
            channels.push_back(ImageChannel{std::move(name), std::vector<float>(pixels, 0.0f)});
            return channels.size() - 1;
        };
        for (const char* c : {"R", "G", "B", "A"}) add(c);
        if (options.surface) {
            surface_first = channels.size();
            for (const char* layer : {"N", "P"})
                for (const char* c : {"X", "Y", "Z"}) add(std::string(layer) + "." + c);
            add("Z");
        }
        if (options.terms) {
            terms_first = channels.size();
            for (const char* layer : {"ambient", "diffuse", "specular", "emission"})
                for (const char* c : {"R", "G", "B"}) add(std::string(layer) + "." + c);
        }
        if (options.surface) material_index = add(kMaterialChannel);
        if (options.ids) {
            ids_first = channels.size();
            add(kObjectChannel);
            add(kPrimitiveChannel);
        }
        if (options.shadowed) shadowed_index = add(kShadowedChannel);
    }

    void store(std::size_t pixel, const ReferencePixel& s) {
        auto put3 = [&](std::size_t first, const glm::dvec3& v) {
            const glm::dvec3 f = finiteRadiance(v);
            for (int c = 0; c < 3; ++c) channels[first + c].values[pixel] = float(f[c]);
        };
        put3(0, s.color);
        channels[3].values[pixel] = float(s.alpha);
        if (terms_first) {
            put3(terms_first, s.ambient);
            put3(terms_first + 3, s.diffuse);
            put3(terms_first + 6, s.specular);
            put3(terms_first + 9, s.emission);
        }
        if (surface_first) {
            for (int c = 0; c < 3; ++c) {
                channels[surface_first + c].values[pixel] = float(s.normal[c]);
                channels[surface_first + 3 + c].values[pixel] = float(s.position[c]);
            }
            channels[surface_first + 6].values[pixel] = float(s.depth);
        }
        if (material_index) channels[material_index].values[pixel] = float(s.material);
        if (ids_first) {
            channels[ids_first].values[pixel] = float(s.object);
            channels[ids_first + 1].values[pixel] = float(s.primitive);
        }
        if (shadowed_index) channels[shadowed_index].values[pixel] = float(s.shadowed);
    }
};

int threadCount(const ReferenceOptions& options, int rows) {
    int n = options.threads > 0 ? options.threads : int(std::thread::hardware_concurrency());
    return std::clamp(n, 1, std::max(1, rows));
}

}  // namespace

// The pieces reference one another (the tracer borrows the geometry and camera), so they live
// together behind one pointer that a move does not disturb.
struct ReferenceRenderer::State {
    const Scene& scene;
    ReferenceOptions options;
    CameraRays camera;
    SceneGeometry geometry;
    ShadingScene shading;
    PixelTracer tracer;
    std::optional<OutlineRule> outline;  // on the sample grid, when the scene asks for one
    double bvh_seconds = 0.0;

    State(const Scene& s, const ReferenceOptions& o, CameraRays c, SceneGeometry g,
          ShadingScene sh, double seconds)
        : scene(s), options(o), camera(std::move(c)), geometry(std::move(g)),
          shading(std::move(sh)), tracer(geometry, camera, shading), bvh_seconds(seconds) {
        if (s.image.outline)
            outline = OutlineRule::make(*s.image.outline, o.samples,
                                        s.camera.projection == Projection::Orthographic);
    }
    int gridWidth() const { return scene.image.width * options.samples; }
    int gridHeight() const { return scene.image.height * options.samples; }
};

Result<ReferenceRenderer> ReferenceRenderer::make(const Scene& scene,
                                                  const ReferenceOptions& options) {
    if (!(options.cutoff >= 0.0) || !std::isfinite(options.cutoff))
        return badInput(message("reference: cutoff ", options.cutoff, " must be finite and >= 0"));
    if (options.samples < 1 || options.samples > kMaxSamples)
        return badInput(message("reference: samples ", options.samples, " outside 1..", kMaxSamples));
    // Rays through the pixel centres of the image `samples` times larger: the sample positions.
    auto camera = CameraRays::make(scene.camera, scene.image.width * options.samples,
                                   scene.image.height * options.samples);
    if (!camera) return std::unexpected(camera.error());
    const auto start = std::chrono::steady_clock::now();
    auto geometry = buildSceneGeometry(scene);
    if (!geometry) return std::unexpected(geometry.error());
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return ReferenceRenderer(std::make_unique<State>(scene, options, std::move(*camera),
                                                     std::move(*geometry),
                                                     prepareShadingScene(scene, options.cutoff),
                                                     seconds));
}

ReferenceRenderer::ReferenceRenderer(std::unique_ptr<State> state) : state_(std::move(state)) {}
ReferenceRenderer::ReferenceRenderer(ReferenceRenderer&&) noexcept = default;
ReferenceRenderer& ReferenceRenderer::operator=(ReferenceRenderer&&) noexcept = default;
ReferenceRenderer::~ReferenceRenderer() = default;

double ReferenceRenderer::bvhBuildSeconds() const { return state_->bvh_seconds; }
std::size_t ReferenceRenderer::bvhTriangles() const {
    return state_->geometry.bvh.triangles().size();
}

namespace {

// The mean of the pixel's N x N samples; ids from the centre one (a = b = N / 2). A sample
// that `outlined(x, y)` (on the sample grid) marks takes the outline colour over whatever
// was composited there, as the GL outline pass overwrites the radiance after transparency;
// its terms stay those of its surface (as in a dump).
template <class Outlined>
ReferencePixel resolvedPixel(const PixelTracer& tracer, const OutlineRule* outline, int i, int j,
                             int n, std::vector<TransparentHit>& scratch, const Outlined& outlined) {
    auto sample = [&](int x, int y) {
        ReferencePixel s = tracer.trace(x, y, scratch);
        if (outline && outlined(x, y)) {
            s.color = outline->color();
            s.outline_samples = 1;
        }
        return s;
    };
    if (n == 1) return sample(i, j);
    ReferencePixel out;
    out.color = glm::dvec3(0.0);
    for (int b = 0; b < n; ++b)
        for (int a = 0; a < n; ++a) {
            const ReferencePixel s = sample(i * n + a, j * n + b);
            out.color += s.color;
            out.alpha += s.alpha;
            out.ambient += s.ambient;
            out.diffuse += s.diffuse;
            out.specular += s.specular;
            out.emission += s.emission;
            out.outline_samples += s.outline_samples;
            if (a == n / 2 && b == n / 2) {
                out.object = s.object;
                out.primitive = s.primitive;
                out.material = s.material;
                out.normal = s.normal;
                out.position = s.position;
                out.depth = s.depth;
                out.shadowed = s.shadowed;
            }
        }
    const double inv = 1.0 / double(n * n);
    out.color *= inv;
    out.alpha *= inv;
    out.ambient *= inv;
    out.diffuse *= inv;
    out.specular *= inv;
    out.emission *= inv;
    return out;
}

// Runs fn(row, scratch) for every row in 0..rows-1 on `threads` workers, rows handed out one
// at a time: cost varies a lot between rows (sky versus geometry), so a shared counter
// balances better than fixed bands. False when memory ran out (every worker stops).
template <class Fn>
bool forEachRow(int rows, int threads, const Fn& fn) {
    std::atomic<int> next_row{0};
    std::atomic<bool> failed{false};
    auto work = [&] {
        try {
            std::vector<TransparentHit> scratch;
            for (int j = next_row++; j < rows; j = next_row++) fn(j, scratch);
        } catch (const std::bad_alloc&) {
            // Only the transparency scratch list allocates; stop every worker.
            failed = true;
            next_row = rows;
        }
    };
    {
        std::vector<std::jthread> workers;
        for (int k = 1; k < threads; ++k) {
            try {
                workers.emplace_back(work);
            } catch (const std::system_error&) {
                break;  // the system gives no more threads: render with those we have
            }
        }
        work();
    }  // joins
    return !failed;
}

}  // namespace

ReferencePixel ReferenceRenderer::pixel(int i, int j) const {
    const State& st = *state_;
    std::vector<TransparentHit> scratch;
    const OutlineRule* outline = st.outline ? &*st.outline : nullptr;
    // One pixel alone: the outline's neighbours are traced on demand.
    auto at = [&st](int x, int y) { return st.tracer.outlineSample(x, y); };
    return resolvedPixel(st.tracer, outline, i, j, st.options.samples, scratch, [&](int x, int y) {
        return outline->outlined(x, y, st.gridWidth(), st.gridHeight(), at);
    });
}

Result<ChannelImage> ReferenceRenderer::render() const {
    const Scene& scene = state_->scene;
    const ReferenceOptions& options = state_->options;
    const PixelTracer& tracer = state_->tracer;
    const int width = scene.image.width;
    const int height = scene.image.height;
    auto outOfMemory = [&] {
        return runtimeError(message("reference: out of memory for a ", width, "x", height,
                                    " image"));
    };

    std::optional<ChannelSet> channels;
    try {
        channels.emplace(std::size_t(width) * std::size_t(height), options);
    } catch (const std::bad_alloc&) {
        return outOfMemory();
    }
    ChannelSet& out = *channels;
    const State& st = *state_;
    const OutlineRule* outline = st.outline ? &*st.outline : nullptr;
    const int n = options.samples;
    const int grid_w = st.gridWidth(), grid_h = st.gridHeight();
    // The outline needs neighbours, so it is a second pass: first every sample's view
    // distance and normal (the reference's G-buffer), then the rule over that buffer.
    std::vector<OutlineSample> gbuffer;
    if (outline) {
        try {
            gbuffer.resize(std::size_t(grid_w) * std::size_t(grid_h));
        } catch (const std::bad_alloc&) {
            return outOfMemory();
        }
    }
    ProgressReporter progress("reference", std::uint64_t(height) * (outline ? 2 : 1), !options.progress);
    const int threads = threadCount(options, height);
    bool ok = true;
    if (outline)
        ok = forEachRow(height, threads, [&](int j, std::vector<TransparentHit>&) {
            for (int y = j * n; y < (j + 1) * n; ++y)
                for (int x = 0; x < grid_w; ++x)
                    gbuffer[std::size_t(y) * grid_w + x] = tracer.outlineSample(x, y);
            progress.advance();
        });
    auto at = [&](int x, int y) { return gbuffer[std::size_t(y) * grid_w + x]; };
    auto outlined = [&](int x, int y) { return outline->outlined(x, y, grid_w, grid_h, at); };
    if (ok)
        ok = forEachRow(height, threads, [&](int j, std::vector<TransparentHit>& scratch) {
            for (int i = 0; i < width; ++i)
                out.store(std::size_t(j) * width + i,
                          resolvedPixel(tracer, outline, i, j, n, scratch, outlined));
            progress.advance();
        });
    progress.finish();
    if (!ok) return outOfMemory();

    ChannelImage image;
    image.width = width;
    image.height = height;
    image.channels = std::move(out.channels);
    image.string_attributes["gbr.renderer"] = "reference";
    image.string_attributes["gbr.scene"] = scene.source;
    image.string_attributes["gbr.cutoff"] = message(options.cutoff);
    if (options.samples > 1) image.string_attributes["gbr.samples"] = message(options.samples);
    return image;
}

Result<ChannelImage> renderReference(const Scene& scene, const ReferenceOptions& options) {
    auto renderer = ReferenceRenderer::make(scene, options);
    if (!renderer) return std::unexpected(renderer.error());
    return renderer->render();
}

}  // namespace gbr
