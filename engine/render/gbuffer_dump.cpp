#include "render/gbuffer_dump.h"

#include "image/channel_names.h"

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <limits>

namespace gbr {

const std::vector<std::string>& dumpLayerNames() {
    static const std::vector<std::string> kNames = [] {
        std::vector<std::string> names = {"RGBA", "albedo", "N", "P", "Z"};
        for (const DumpTerm& t : kDumpTerms)
            if (t.colour) names.push_back(t.layer);
        for (const char* id : {"material", "object", "primitive"}) names.push_back(id);
        for (const DumpTerm& t : kDumpTerms)
            if (!t.colour) names.push_back(t.layer);
        names.push_back("shadowed");  // only in frames with a shadow map (SPEC 7)
        return names;
    }();
    return kNames;
}

namespace {

// Appends channels `names` taken from components [0, names.size()) of a 4-float buffer,
// with `background` where the pixel holds no surface.
void addFromRgba(ChannelImage& out, const std::vector<float>& rgba, const std::vector<bool>& surface,
                 std::initializer_list<const char*> names, float background) {
    int c = 0;
    for (const char* name : names) {
        ImageChannel channel{name, std::vector<float>(surface.size())};
        for (std::size_t i = 0; i < surface.size(); ++i)
            channel.values[i] = surface[i] ? rgba[4 * i + c] : background;
        out.channels.push_back(std::move(channel));
        ++c;
    }
}

bool wanted(const std::vector<std::string>& layers, const char* name) {
    return layers.empty() || std::find(layers.begin(), layers.end(), name) != layers.end();
}

}  // namespace

Result<void> validateDumpLayers(const std::vector<std::string>& layers) {
    const std::vector<std::string>& names = dumpLayerNames();
    for (const std::string& l : layers)
        if (std::find(names.begin(), names.end(), l) == names.end()) {
            std::string known;
            for (const std::string& name : names) known += (known.empty() ? "" : ", ") + name;
            return badInput("--layers: unknown layer '" + l + "' (known: " + known + ")");
        }
    return {};
}

Result<ChannelImage> buildGBufferDump(const FrameResult& frame, const ViewSetup& view,
                                      const std::vector<std::string>& layers) {
    if (auto ok = validateDumpLayers(layers); !ok) return std::unexpected(ok.error());
    if (!frame.dump) return runtimeError("internal: the frame was not rendered for a dump");
    const DumpBuffers& d = *frame.dump;
    const std::size_t n = std::size_t(frame.radiance.width) * frame.radiance.height;
    // The decode pass wrote albedo alpha 1 on surfaces and cleared the background to 0.
    std::vector<bool> surface(n);
    for (std::size_t i = 0; i < n; ++i) surface[i] = d.albedo[4 * i + 3] != 0.0f;

    ChannelImage out;
    out.width = frame.radiance.width;
    out.height = frame.radiance.height;
    if (wanted(layers, "RGBA")) {
        std::vector<bool> all(n, true);
        addFromRgba(out, frame.radiance.pixels, all, {"R", "G", "B", "A"}, 0.0f);
    }
    if (wanted(layers, "albedo")) addFromRgba(out, d.albedo, surface, {"albedo.R", "albedo.G", "albedo.B"}, 0.0f);
    // World-space N and P and the view-axis distance, as the decode pass wrote them.
    if (wanted(layers, "N")) addFromRgba(out, d.world_normal, surface, {"N.X", "N.Y", "N.Z"}, 0.0f);
    if (wanted(layers, "P")) addFromRgba(out, d.world_position, surface, {"P.X", "P.Y", "P.Z"}, 0.0f);
    if (wanted(layers, "Z")) {
        std::vector<float> depth(4 * n);
        for (std::size_t i = 0; i < n; ++i) depth[4 * i] = d.world_position[4 * i + 3];
        addFromRgba(out, depth, surface, {"Z"}, std::numeric_limits<float>::infinity());
    }
    for (const DumpTerm& t : kDumpTerms) {
        if (!t.colour || !wanted(layers, t.layer)) continue;
        const std::string l = t.layer;
        const std::string names[3] = {l + ".R", l + ".G", l + ".B"};
        for (int c = 0; c < 3; ++c) {
            ImageChannel channel{names[c], std::vector<float>(n, 0.0f)};
            for (std::size_t i = 0; i < n; ++i)
                if (surface[i]) channel.values[i] = (d.*t.values)[4 * i + c];
            out.channels.push_back(std::move(channel));
        }
    }
    if (wanted(layers, "material")) {
        std::vector<float> material(4 * n);
        for (std::size_t i = 0; i < n; ++i) material[4 * i] = d.world_normal[4 * i + 3];
        addFromRgba(out, material, surface, {kMaterialChannel}, -1.0f);
    }
    if (wanted(layers, "object")) out.channels.push_back({kObjectChannel, frame.object_ids});
    if (wanted(layers, "primitive")) out.channels.push_back({kPrimitiveChannel, frame.primitive_ids});
    for (const DumpTerm& t : kDumpTerms) {
        if (t.colour || !wanted(layers, t.layer)) continue;
        const std::string name = singleChannelName(t.layer);
        addFromRgba(out, d.*t.values, surface, {name.c_str()}, 0.0f);
    }
    // SPEC 7's shadowed: the lighting shaders count it beside the evaluated lights (y of the
    // light-count layer); written, like the reference's, when some light has a map.
    if (!frame.plan.shadow_maps.empty() && wanted(layers, "shadowed")) {
        std::vector<float> shadowed(4 * n);
        for (std::size_t i = 0; i < n; ++i) shadowed[4 * i] = d.light_count[4 * i + 1];
        const std::string name = singleChannelName("shadowed");
        addFromRgba(out, shadowed, surface, {name.c_str()}, 0.0f);
    }

    // OpenEXR's standard attributes (ImfStandardAttributes.h) use RenderMan conventions:
    // worldToCamera maps into a camera space looking along +z, worldToNDC maps the visible
    // image to [0,1]^2 with (0,0) at the top-left. gbr's own GL matrices travel as gbr.* too.
    const glm::dmat4 flip_z = glm::scale(glm::dmat4(1.0), glm::dvec3(1.0, 1.0, -1.0));
    glm::dmat4 clip_to_ndc(1.0);  // x' = (x + w) / 2, y' = (w - y) / 2 before the divide by w
    clip_to_ndc[0][0] = 0.5;
    clip_to_ndc[1][1] = -0.5;
    clip_to_ndc[3][0] = 0.5;
    clip_to_ndc[3][1] = 0.5;
    auto put = [&out](const char* name, const glm::dmat4& m) {
        const glm::mat4 f(m);  // glm's column-major memory order is Imath's row-vector M44f
        out.matrix_attributes[name].assign(glm::value_ptr(f), glm::value_ptr(f) + 16);
    };
    put("worldToCamera", flip_z * view.view);
    put("worldToNDC", clip_to_ndc * view.projection * view.view);
    put("gbr.worldToView", view.view);
    put("gbr.projection", view.projection);
    out.string_attributes["gbr.cameraPosition"] = std::to_string(view.eye.x) + " " +
                                                  std::to_string(view.eye.y) + " " + std::to_string(view.eye.z);
    return out;
}

}  // namespace gbr
