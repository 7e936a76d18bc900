// Renders one frame of a scene: plans it, uploads what the plan needs, chains the passes,
// reads back the linear HDR image. The one place where passes are put together.
#pragma once

#include "gl/vertex_array.h"
#include "image/image.h"
#include "passes/program_cache.h"
#include "render/frame_plan.h"
#include "scene/scene.h"
#include "util/error.h"

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace gbr {

struct PassTiming {
    std::string pass;
    double ms = 0.0;
};

// Everything `gbr dump` reads back besides the radiance, top-down, 4 floats per pixel.
struct DumpBuffers {
    std::vector<float> position;  // view space xyz, w = 1 on surfaces
    std::vector<float> normal;    // view space unit xyz, w = material index
    std::vector<float> albedo;
    std::vector<float> ambient, diffuse, specular, emission, light_count;
};

struct FrameResult {
    ImageRGBA radiance;  // linear, top-down; A = 1 on surfaces, 0 on background
    // object and primitive ids of the visible opaque surface (-1 = background), when asked.
    std::vector<float> object_ids;
    std::vector<float> primitive_ids;
    std::optional<DumpBuffers> dump;  // with RenderOptions::dump
    FramePlan plan;
    std::vector<PassTiming> timings;  // wall ms around glFinish, per pass run
    double total_ms = 0.0;
    std::size_t covered_pixels = 0;
    std::uint64_t pixel_light_pairs = 0;  // lights evaluated, summed over covered pixels
};

struct GlInfo {
    std::string backend;
    std::string version;
    std::string renderer;
    std::string vendor;
};
GlInfo queryGlInfo(const std::string& backend);

// Lives as long as the GL context; keeps compiled programs between frames.
class Renderer {
public:
    Renderer();
    // Plans the frame without GL (for --explain, gbr info).
    static FramePlan plan(const Scene& scene, const RenderOptions& options);
    Result<FrameResult> render(const Scene& scene, const RenderOptions& options);
    const ProgramCache& programs() const { return programs_; }

private:
    ProgramCache programs_;
    gl::VertexArray fullscreen_;
};

}  // namespace gbr
