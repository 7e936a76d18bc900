#include "passes/culled_lighting_pass.h"

#include "frame/gbuffer_layout.h"
#include "passes/bindings.h"
#include "passes/shadow_pass.h"
#include "lighting/light_volumes.h"
#include "passes/frame_context.h"
#include "passes/lighting_pass.h"
#include "passes/target_pool.h"
#include "util/shading_constants.h"

#include <algorithm>
#include <cmath>
#include <span>
#include <thread>

namespace gbr {

namespace {

// The view-axis distance of reversed-Z depth d (> 0) under `projection`, in double: the
// inverse projection of (0, 0, d) gives z / w.
double viewDistanceOfDepth(const glm::dmat4& inverse_projection, double d) {
    const glm::dvec4 v = inverse_projection * glm::dvec4(0.0, 0.0, d, 1.0);
    return -v.z / v.w;
}

// How many steps of the float depth buffer each tile's depth bounds are widened by (as the
// light volumes' depth test is, lighting/light_volumes.h).
constexpr double kTileDepthSteps = 8.0;

struct TileDepths {
    std::vector<DepthRange> tiles;  // view-axis distance bounds per tile (empty: background)
    DepthRange visible;             // over every covered pixel
    std::vector<float> depth;       // the raw depth, bottom-up, for the oracle
};

TileDepths tileDepthBounds(const gl::Texture2D& depth_texture, const TileGrid& grid, const glm::dmat4& projection) {
    TileDepths out;
    const int w = depth_texture.width(), h = depth_texture.height();
    out.depth.resize(std::size_t(w) * std::size_t(h));
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glGetTextureImage(depth_texture.id(), 0, GL_DEPTH_COMPONENT, GL_FLOAT, GLsizei(out.depth.size() * 4),
                      out.depth.data());
    // Raw depth bounds per tile first (reversed-Z: larger is nearer), then two conversions.
    std::vector<float> lo(grid.tileCount(), 2.0f), hi(grid.tileCount(), -1.0f);
    const int tx_count = grid.tilesX();
    for (int y = 0; y < h; ++y) {
        const int ty = y / grid.tile_size;
        for (int x = 0; x < w; ++x) {
            const float d = out.depth[std::size_t(y) * std::size_t(w) + std::size_t(x)];
            if (!(d > 0.0f)) continue;  // background
            const std::size_t t = std::size_t(ty) * std::size_t(tx_count) + std::size_t(x / grid.tile_size);
            lo[t] = std::min(lo[t], d);
            hi[t] = std::max(hi[t], d);
        }
    }
    const glm::dmat4 inverse = glm::inverse(projection);
    out.tiles.resize(grid.tileCount());
    for (std::size_t t = 0; t < out.tiles.size(); ++t) {
        if (hi[t] < 0.0f) continue;
        // Nearest surface = largest reversed-Z depth; farthest = smallest. Each bound is
        // widened by kTileDepthSteps steps of the float depth buffer: the G-buffer's position
        // (which picks the pixel's cluster) and the depth buffer round the same surface
        // differently, by steps that an orthographic camera's linear depth makes as large as
        // a metre (docs/light-culling.md, "Cells").
        const double nearest = viewDistanceOfDepth(inverse, hi[t]), farthest = viewDistanceOfDepth(inverse, lo[t]);
        out.tiles[t].include(nearest - kTileDepthSteps * depthStepAt(projection, nearest));
        out.tiles[t].include(farthest + kTileDepthSteps * depthStepAt(projection, farthest));
        out.visible.include(out.tiles[t].min);
        out.visible.include(out.tiles[t].max);
    }
    return out;
}

// SPEC 9's oracle at one point (shading space, as the lights): the light's incident intensity reaches the
// cutoff, inside its range and cone. Evaluated only for lights in the point's cell list,
// which culling guarantees to hold every light that reaches the cell.
bool reaches(const GpuLight& g, bool coned, const glm::dvec3& p, double eps) {
    const glm::dvec3 from = p - glm::dvec3(g.position_range);
    const double d = glm::length(from);
    const glm::dvec3 abc(g.attenuation_one_minus_cos_inner);
    const double peak = std::max({double(g.intensity_exponent.r), double(g.intensity_exponent.g),
                                  double(g.intensity_exponent.b)});
    if (peak / std::max(abc.x + abc.y * d + abc.z * d * d, kMinAttenuation) < eps) return false;
    if (g.position_range.w > 0.0f && d >= g.position_range.w) return false;
    if (!coned || d == 0.0) return true;
    return 1.0 - glm::dot(from / d, glm::dvec3(g.direction_one_minus_cos_cutoff)) <= g.direction_one_minus_cos_cutoff.w;
}

// The point and spot lights (directional lights are never listed: every pixel evaluates
// them) binned into the tiles of `grid`, or into `clusters` whose slices span the visible
// geometry's depth, not the camera's (possibly infinite) far. Records the grid in `out`.
Result<LightBins> binLights(const FrameContext& frame, const TileGrid& grid, const TileDepths& depths,
                            ClusterGrid* clusters, LightCullingResult& out) {
    const LightList& lights = frame.plan.lights;
    const std::size_t first = lights.unboundedEnd();
    const std::span<const LightBounds> bounds(lights.bounds.data() + first, lights.bounds.size() - first);
    out.tiles_x = grid.tilesX();
    out.tiles_y = grid.tilesY();
    // The GL driver is idle while the CPU bins (the depth bounds were read back), so many
    // lights are binned on every core (the lists do not depend on the thread count); below
    // 4096 the threads' start-up measured as much as it saved.
    BinningOptions binning;
    if (bounds.size() >= 4096) binning.threads = int(std::max(1u, std::thread::hardware_concurrency()));
    if (!clusters) {
        out.slices = 1;
        return binLightsToTiles(bounds, frame.view.projection, grid, depths.tiles, binning);
    }
    if (!depths.visible.empty()) {
        clusters->near = std::max(depths.visible.min, 1e-6);
        clusters->far = std::max(depths.visible.max, clusters->near * (1.0 + 1e-6));
    }
    auto bins = binLightsToClusters(bounds, frame.view.projection, *clusters, depths.tiles, binning);
    out.slices = clusters->slices;
    out.slice_scale = clusters->sliceScale();
    out.slice_bias = clusters->sliceBias();
    return bins;
}

// The statistics of the lists from their lengths, one per cell (the CPU's bins, or the
// compute pass's per-tile counts).
LightCullingStats listStats(std::span<const std::uint32_t> counts) {
    LightCullingStats stats;
    stats.cells = counts.size();
    std::size_t occupied = 0;
    for (std::uint32_t n : counts) {
        stats.listed_pairs += n;
        stats.max_list = std::max<std::size_t>(stats.max_list, n);
        occupied += n > 0;
    }
    stats.average_list = occupied ? double(stats.listed_pairs) / double(occupied) : 0.0;
    return stats;
}

// The cell table (offset, count per cell) and the indices, which refer to the full light list
// (the bins index the span after the `first` directional lights), into the buffer textures.
Result<void> uploadLists(const LightBins& bins, std::size_t first, gl::BufferTexture& cells,
                         gl::BufferTexture& indices_table) {
    std::vector<std::uint32_t> indices(bins.indices);
    for (std::uint32_t& i : indices) i += std::uint32_t(first);
    std::vector<std::uint32_t> table(2 * bins.cellCount());
    for (std::size_t c = 0; c < bins.cellCount(); ++c) {
        table[2 * c] = bins.offsets[c];
        table[2 * c + 1] = bins.counts[c];
    }
    // Texel indices are ints in GLSL, and a buffer texture addresses a limited count.
    const std::size_t texel_limit = std::min<std::size_t>(gl::maxBufferTextureTexels(), std::size_t(1) << 31);
    if (indices.size() > texel_limit || bins.cellCount() > texel_limit)
        return std::unexpected(Error{ExitCode::Runtime, "light lists of " + std::to_string(indices.size()) +
                                                            " entries in " + std::to_string(bins.cellCount()) +
                                                            " cells exceed the GL limit of " +
                                                            std::to_string(texel_limit) + " texels per buffer texture"});
    cells.upload("light.cells", GL_RG32UI, table.data(), table.size() * 4);
    indices_table.upload("light.indices", GL_R32UI, indices.data(), indices.size() * 4);
    return {};
}

// SPEC 9's oracle over the frame: the pixel-light pairs whose incident intensity reaches the
// cutoff, from the depth buffer in double. Every directional light counts at every covered
// pixel; the others are tested in the pixel's cell list only, which holds every light that
// reaches the cell.
std::uint64_t countOraclePairs(const FrameContext& frame, const TileGrid& grid, const TileDepths& depths,
                               const ClusterGrid* clusters, const LightBins& bins) {
    const LightList& lights = frame.plan.lights;
    const std::size_t first = lights.unboundedEnd();
    const glm::dmat4 inverse = glm::inverse(frame.view.projection);
    const int w = grid.width, h = grid.height;
    std::uint64_t pairs = 0;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const double d = depths.depth[std::size_t(y) * std::size_t(w) + std::size_t(x)];
            if (!(d > 0.0)) continue;
            const glm::dvec4 ndc(2.0 * (x + 0.5) / w - 1.0, 2.0 * (y + 0.5) / h - 1.0, d, 1.0);
            const glm::dvec4 v = inverse * ndc;
            const glm::dvec3 p = glm::dvec3(v) / v.w;
            std::size_t cell =
                std::size_t(y / grid.tile_size) * std::size_t(grid.tilesX()) + std::size_t(x / grid.tile_size);
            if (clusters) cell += std::size_t(clusters->sliceOf(-p.z)) * grid.tileCount();
            // The lights live in shading space (frame/shading_origin.h).
            const glm::dvec3 shaded = p - frame.view.shading_origin;
            pairs += first;
            for (std::uint32_t i : bins.list(cell)) {
                const std::size_t index = first + i;
                pairs += reaches(lights.lights[index], lightKind(lights.kindAt(index)).coned, shaded, frame.options.cutoff);
            }
        }
    return pairs;
}

// The most point and spot lights tiled_lighting.comp takes: its long loop form runs up to
// N / 256 + N / 32 + N iterations for N lights, all under llvmpipe's 65535 (with room for
// the directional lights' loop). Beyond, --culling gpu falls back to the CPU's lists.
constexpr std::size_t kGpuCullingMaxLights = 60000;

void addCullingPass(PassGraph& graph, const FrameContext& frame, bool clustered, LightCullingResult& culling,
                    const std::string& note = "") {
    const int tile = frame.options.tile_size;
    const TileGrid grid{frame.view.width, frame.view.height, tile};
    const std::size_t cells = grid.tileCount() * std::size_t(clustered ? frame.options.cluster_slices : 1);
    const std::size_t lights = frame.plan.lights.lights.size() - frame.plan.lights.unboundedEnd();
    PassDeclaration pass{
        .name = "light-culling",
        .reads = {kDepthAttachment, resource::kLights},
        .modifies = {{resource::kLightCells, resource::kCulledLightCells},
                     {resource::kLightIndices, resource::kCulledLightIndices}},
        .enabled = true,
        .reason = "on the CPU: " + std::to_string(lights) + " point and spot light" + (lights == 1 ? "" : "s") +
                  " binned into " + std::to_string(cells) + " " + (clustered ? "clusters (" : "tiles (") +
                  std::to_string(tile) + " px" +
                  (clustered ? " x " + std::to_string(frame.options.cluster_slices) + " depth slices)" : ")") +
                  " from the depth buffer's bounds" + note,
    };
    pass.execute = [&frame, grid, clustered, &out = culling](PassResources& res) -> Result<void> {
        const TileDepths depths = tileDepthBounds(res.texture(kDepthAttachment), grid, frame.view.projection);
        ClusterGrid clusters{grid, frame.options.cluster_slices, 1.0, 2.0};
        auto bins = binLights(frame, grid, depths, clustered ? &clusters : nullptr, out);
        if (!bins) return std::unexpected(bins.error());
        out.stats = listStats(bins->counts);
        out.stats.culling = LightCulling::Cpu;
        if (auto ok = uploadLists(*bins, frame.plan.lights.unboundedEnd(), res.writableTable(resource::kCulledLightCells),
                                  res.writableTable(resource::kCulledLightIndices));
            !ok)
            return ok;
        if (frame.options.oracle) {
            out.stats.oracle_pairs = countOraclePairs(frame, grid, depths, clustered ? &clusters : nullptr, *bins);
            out.stats.oracle_counted = true;
        }
        return {};
    };
    graph.addPass(std::move(pass));
}

// Strategy tiled culled on the GPU: one compute pass that bounds each tile's shaded points,
// lists the lights that can reach them and shades with the list (shaders/tiled_lighting.comp).
// It writes what the fragment lighting pass writes: the radiance (background, alpha 0, where
// there is no geometry) and, for dumps, the terms.
void addGpuTiledLightingPass(PassGraph& graph, const FrameContext& frame, LightCullingResult& culling) {
    const auto present = lightingAttachments(frame);
    const bool terms = frame.options.dump;
    const int tile = frame.options.tile_size;
    const std::size_t bounded = frame.plan.lights.lights.size() - frame.plan.lights.unboundedEnd();
    PassDeclaration pass = lightingPassDeclaration(
        frame, "strategy tiled, culled on the GPU: a compute workgroup per " + std::to_string(tile) + "x" +
                   std::to_string(tile) + " px tile bounds its surfaces, lists which of the " +
                   std::to_string(bounded) + " point and spot light" + (bounded == 1 ? "" : "s") +
                   " can reach them, " + std::to_string(tile * tile) +
                   " at a time, and shades its pixels with that list; background pixels not lit");
    pass.execute = [&frame, present, terms, tile, bounded, &out = culling](PassResources& res) -> Result<void> {
        ShaderFeatures features = frame.plan.features;
        features.light_lists = 0;
        features.tile_size = unsigned(tile);
        // A pixel's loops may cover every positioned light (see tiled_lighting.comp).
        features.long_light_loops = bounded + frame.plan.lights.unboundedEnd() > kPlainLightLoopLimit ||
                                    frame.options.disable_skips;
        features.textures = false;  // textures were sampled by the geometry pass
        features.write_ids = false;
        features.write_terms = terms && res.has(resource::kTerms);
        auto program = frame.programs->getCompute("tiled_lighting.comp", features);
        if (!program) return std::unexpected(program.error());
        const int w = res.width(), h = res.height();
        const TileGrid grid{w, h, tile};
        out.tiles_x = grid.tilesX();
        out.tiles_y = grid.tilesY();
        out.slices = 1;
        const std::size_t tiles = grid.tileCount();
        if (out.tile_listed.size() < tiles * 4)
            out.tile_listed = gl::Buffer::create("tile listed lights", tiles * 4, nullptr, true);
        out.tile_listed.bindBase(GL_SHADER_STORAGE_BUFFER, binding::kTileListed);
        bindShadowMaps(res, frame);
        for (const GBufferAttachment& a : present)
            if (a.unit >= 0) res.texture(a.resource()).bind(GLuint(a.unit));
        glBindImageTexture(0, res.texture(resource::kRadiance).id(), 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RGBA32F);
        if (features.write_terms)
            for (int i = 0; i < kTermLayers; ++i)
                glBindImageTexture(GLuint(1 + i), res.texture(resource::kTerms, i).id(), 0, GL_FALSE, 0,
                                   GL_WRITE_ONLY, GL_RGBA32F);
        const gl::Program& p = **program;
        p.set("u_size", glm::uvec2(unsigned(w), unsigned(h)));
        // What the passes after read (sampling, framebuffers, readback) and the counters'
        // readback wait for the stores.
        constexpr GLbitfield kAfter = GL_TEXTURE_FETCH_BARRIER_BIT | GL_FRAMEBUFFER_BARRIER_BIT |
                                      GL_PIXEL_BUFFER_BARRIER_BIT | GL_TEXTURE_UPDATE_BARRIER_BIT |
                                      GL_SHADER_IMAGE_ACCESS_BARRIER_BIT | GL_BUFFER_UPDATE_BARRIER_BIT |
                                      GL_SHADER_STORAGE_BARRIER_BIT;
        p.dispatch(unsigned(grid.tilesX()), unsigned(grid.tilesY()), 1, kAfter);
        for (int i = 0; i <= (features.write_terms ? kTermLayers : 0); ++i)
            glBindImageTexture(GLuint(i), 0, 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RGBA32F);
        // The statistics: a few kilobytes (one word a tile), after a pass the renderer waits
        // for anyway.
        std::vector<std::uint32_t> listed(tiles);
        glGetNamedBufferSubData(out.tile_listed.id(), 0, GLsizeiptr(tiles * 4), listed.data());
        out.stats = listStats(listed);
        out.stats.culling = LightCulling::Gpu;
        return {};
    };
    graph.addPass(std::move(pass));
}

}  // namespace

LightCulling resolvedCulling(const RenderOptions& options, const FramePlan& plan) {
    if (plan.strategy != LightingStrategy::Tiled) return LightCulling::Cpu;
    if (options.culling != LightCulling::Auto) return options.culling;
    // On llvmpipe the CPU's lists and the fragment loop measured faster at every light count
    // (docs/benchmarks.md, "Culling on the GPU"): the compute shader's light evaluations cost
    // several times the fragment shader's, more than the readback and the binning save.
    return LightCulling::Cpu;
}

bool tiledLightingOnTheGpu(const FrameContext& frame) {
    const std::size_t bounded = frame.plan.lights.lights.size() - frame.plan.lights.unboundedEnd();
    return resolvedCulling(frame.options, frame.plan) == LightCulling::Gpu && bounded <= kGpuCullingMaxLights;
}

void addTiledPasses(PassGraph& graph, const FrameContext& frame, LightCullingResult& culling) {
    std::string note;
    if (tiledLightingOnTheGpu(frame)) {
        addGpuTiledLightingPass(graph, frame, culling);
        return;
    }
    if (resolvedCulling(frame.options, frame.plan) == LightCulling::Gpu)
        note = " (--culling gpu takes at most " + std::to_string(kGpuCullingMaxLights) +
               " point and spot lights: llvmpipe's loop limit)";
    addCullingPass(graph, frame, false, culling, note);
    addDeferredLightingPass(graph, frame, 1, true, &culling);
}

void addClusteredPasses(PassGraph& graph, const FrameContext& frame, LightCullingResult& culling) {
    addCullingPass(graph, frame, true, culling);
    addDeferredLightingPass(graph, frame, 2, true, &culling);
}

}  // namespace gbr
