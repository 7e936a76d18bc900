// gbr info [SCENE]: the GL backend, version and renderer; with SCENE, what it contains and
// the frame plan it needs, without rendering.
#include "cli/cli_common.h"
#include "cli/subcommands.h"
#include "render/renderer.h"
#include "scene/camera_choice.h"

#include <cstdio>

namespace gbr::cli {

namespace {

class InfoCommand final : public Subcommand {
public:
    void attach(CLI::App& app) override {
        command_ = app.add_subcommand("info", "print the GL backend, version and renderer; with SCENE, its contents and frame plan");
        command_->add_option("SCENE", scene_path_, "scene file to describe (not rendered)");
        addCommonOptions(*command_, options_, {.samples = false, .explain = false, .stats = false});
    }

    int run() override {
        auto context = openContext(options_);
        if (!context) {
            printError(context.error());
            return exitCode(context.error());
        }
        const GlInfo gl = queryGlInfo((*context)->backendName());
        std::printf("backend: %s\nGL version: %s\nGL renderer: %s\nGL vendor: %s\n",
                    gl.backend.c_str(), gl.version.c_str(), gl.renderer.c_str(), gl.vendor.c_str());
        if (scene_path_.empty()) return 0;
        auto scene = loadSceneForCommand(scene_path_, options_);
        if (!scene) {
            printError(scene.error());
            return exitCode(scene.error());
        }
        auto render_options = renderOptionsFrom(options_);
        if (!render_options) {
            printError(render_options.error());
            return exitCode(render_options.error());
        }
        std::size_t vertices = 0;
        for (const Mesh& m : scene->meshes) vertices += m.vertices.size();
        std::printf("scene: %s\nimage: %dx%d\nmeshes: %zu (%zu vertices)\ninstances: %zu\n"
                    "materials: %zu\ntextures: %zu\nlights: %zu\n",
                    scene->source.empty() ? "(built-in)" : scene->source.c_str(),
                    scene->image.width, scene->image.height, scene->meshes.size(), vertices,
                    scene->instances.size(), scene->materials.size(), scene->textures.size(),
                    scene->lights.size());
        if (scene->light_orbits)
            std::printf("animation: light orbits, radius %g m, mean period %g s, seed %llu (played by --frames and "
                        "the viewer; still images use the written positions)\n",
                        scene->light_orbits->radius, scene->light_orbits->period_s,
                        (unsigned long long)scene->light_orbits->seed);
        else
            std::printf("animation: none\n");
        // What --camera can choose, and which one renders.
        std::string cameras;
        for (const SceneCamera& c : scene->cameras) cameras += (cameras.empty() ? "" : ", ") + describeCamera(c);
        const std::string active =
            scene->active_camera >= 0 ? describeCamera(scene->cameras[std::size_t(scene->active_camera)])
            : scene->framing_camera   ? "the framing camera (auto)"
                                      : "the scene's camera";
        std::printf("cameras: %s; rendering with %s\n", cameras.empty() ? "none" : cameras.c_str(),
                    active.c_str());
        auto plan = Renderer::plan(*scene, *render_options);
        if (!plan) {
            printError(plan.error());
            return exitCode(plan.error());
        }
        std::fputs(plan->explain().c_str(), stdout);
        return 0;
    }

private:
    std::string scene_path_;
    CommonOptions options_;
};

}  // namespace

std::unique_ptr<Subcommand> makeInfoCommand() { return std::make_unique<InfoCommand>(); }

}  // namespace gbr::cli
