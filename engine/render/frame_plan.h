// The plan of SPEC 5 for one frame, decided from the scene and the options before any GL
// call: which passes run and why the others are skipped, the G-buffer attachments, the shader
// variant and the light counts. `--explain`, `gbr info SCENE` and `--stats` print it.
#pragma once

#include "lighting/light_list.h"
#include "passes/gbuffer.h"
#include "passes/shader_variant.h"
#include "scene/scene.h"

#include <string>
#include <vector>

namespace gbr {

enum class LightingStrategy { Auto, Forward, DeferredNaive };

const char* strategyName(LightingStrategy s);

struct RenderOptions {
    LightingStrategy strategy = LightingStrategy::Auto;
    double cutoff = 1e-3;    // SPEC 4.4
    bool write_ids = false;  // object/primitive ids (dumps, coverage comparison)
    bool dump = false;       // keep every G-buffer layer and lighting term (gbr dump)
    bool png_output = true;  // the tonemap/encode step runs for PNG outputs only
};

struct PlannedPass {
    std::string name;
    bool runs = false;
    std::string reason;  // why it runs or why it is skipped
};

struct FramePlan {
    LightingStrategy strategy = LightingStrategy::DeferredNaive;  // resolved, never Auto
    std::vector<PlannedPass> passes;
    ShaderFeatures features;
    std::vector<AttachmentInfo> attachments;  // empty for forward
    int gbuffer_bytes_per_pixel = 0;
    LightList lights;  // the culled list, in view space
    std::size_t triangles = 0;
    std::size_t transparent_draws = 0;
    std::vector<std::string> warnings;

    bool runs(const std::string& pass) const;
    std::string explain() const;  // the human-readable plan
};

FramePlan planFrame(const Scene& scene, const RenderOptions& options, LightList lights);

}  // namespace gbr
