// SPEC 5's skips, through the plan and the --stats JSON: what a scene does not need is not run,
// compiled or allocated; enabling one feature brings back exactly its pass or shader path; and
// skipping never changes a pixel (RenderOptions::disable_skips renders the same scene with
// every skip that cannot change the image turned off: the images must be bit-identical,
// because a skipped path only ever adds exact zeros or loops zero times).
#include "support/gl_test_support.h"

#include "gl/shader_source.h"
#include "frame/pass_graph.h"
#include "gl/object.h"
#include "scene/scene_loader.h"

#include <nlohmann/json.hpp>

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>

#include <unistd.h>

namespace gbr::test {
namespace {

// Floor, sphere and cube under one directional light, no specular, no transparency.
Scene baseScene() {
    Scene s = emptyScene(64, 48);
    Material m;
    m.name = "matte";
    m.k_specular = 0.0;
    m.k_diffuse = 0.7;
    s.materials[0].k_specular = 0.0;  // the default material is unused, but keep it honest
    const int mat = addMaterial(s, m);
    addInstance(s, addMesh(s, PrimitiveKind::Plane, 1), glm::scale(glm::dmat4(1.0), glm::dvec3(10, 1, 10)), mat);
    addInstance(s, addMesh(s, PrimitiveKind::Sphere, 24), glm::translate(glm::dmat4(1.0), glm::dvec3(-0.6, 0.5, 0)), mat);
    addInstance(s, addMesh(s, PrimitiveKind::Cube), glm::translate(glm::dmat4(1.0), glm::dvec3(0.7, 0.5, 0.2)), mat);
    lookAt(s, {0, 2, 3.5}, {0, 0.3, 0});
    s.ambient = glm::dvec3(0.1);
    Light sun;
    sun.type = LightType::Directional;
    sun.direction = glm::normalize(glm::dvec3(-0.3, -1, -0.4));
    sun.intensity = glm::dvec3(0.9);
    s.lights.push_back(sun);
    return s;
}

FramePlan planOf(const Scene& s, RenderOptions o = {}) {
    auto plan = Renderer::plan(s, o);
    if (!plan) {
        ADD_FAILURE() << plan.error().message;
        return {};
    }
    return std::move(*plan);
}

std::vector<std::pair<std::string, bool>> passRuns(const FramePlan& plan) {
    std::vector<std::pair<std::string, bool>> out;
    for (const PlannedPass& p : plan.passes) out.emplace_back(p.name, p.runs);
    return out;
}

// The names of the passes whose run flag differs.
std::set<std::string> changedPasses(const FramePlan& a, const FramePlan& b) {
    std::set<std::string> out;
    const auto ra = passRuns(a), rb = passRuns(b);
    EXPECT_EQ(ra.size(), rb.size());
    for (std::size_t i = 0; i < std::min(ra.size(), rb.size()); ++i)
        if (ra[i] != rb[i]) out.insert(ra[i].first);
    return out;
}

std::set<std::string> changedPaths(const FramePlan& a, const FramePlan& b) {
    std::set<std::string> out;
    for (std::size_t i = 0; i < std::min(a.shader_paths.size(), b.shader_paths.size()); ++i)
        if (a.shader_paths[i].compiled != b.shader_paths[i].compiled) out.insert(a.shader_paths[i].name);
    return out;
}

TEST(PassSkipping, OpaqueSceneRunsNoTransparencyAndAllocatesOnlyWhatIsRead) {
    for (LightingStrategy strategy : {LightingStrategy::DeferredNaive, LightingStrategy::Forward}) {
        const FramePlan plan = planOf(baseScene(), {.strategy = strategy});
        EXPECT_FALSE(plan.runs("transparency"));
        EXPECT_FALSE(plan.runs("outline"));
        // Every resource the frame keeps is read by a pass that runs, or is the image: read
        // in any version (versionName: "hdr.radiance@outline" holds hdr.radiance's texels).
        std::set<std::string> read;
        for (const PlannedPass& p : plan.passes)
            if (p.runs)
                for (const std::string& r : p.reads) read.insert(r.substr(0, r.find('@')));
        for (const std::string& r : plan.live_resources)
            EXPECT_TRUE(read.contains(r)) << r << " is allocated but nothing reads it";
        for (const TargetInfo& a : plan.attachments) EXPECT_NE(a.name, "ids") << "nothing reads ids";
        if (strategy == LightingStrategy::Forward) {
            EXPECT_TRUE(plan.attachments.empty());
        }
        EXPECT_EQ(plan.targets.size(), strategy == LightingStrategy::Forward ? 2u : 1u) << "no term targets";
    }
    // ... and a dump brings the ids and the terms back.
    const FramePlan dump = planOf(baseScene(), {.dump = true});
    bool ids = false;
    for (const TargetInfo& a : dump.attachments) ids |= a.name == "ids";
    EXPECT_TRUE(ids);
    EXPECT_TRUE(dump.features.write_terms);
}

TEST(PassSkipping, DirectionalOnlySceneCompilesNoPointOrSpotCode) {
    const Scene s = baseScene();
    const FramePlan plan = planOf(s);
    EXPECT_TRUE(plan.features.directional);
    EXPECT_FALSE(plan.features.point);
    EXPECT_FALSE(plan.features.spot);
    // The programs the frame builds carry that variant, and its source has no point or spot
    // loop (the #ifdefs of common/shading.glsl drop them).
    renderOrFail(s);
    const auto& built = sharedRenderer().programs().built();
    EXPECT_NE(std::find(built.begin(), built.end(), "fullscreen.vert+deferred_lighting.frag [directional]"), built.end());
    EXPECT_NE(std::find(built.begin(), built.end(), "geometry.vert+geometry.frag [directional]"), built.end());
    auto source = gl::assembleShader("deferred_lighting.frag", plan.features.defines());
    ASSERT_TRUE(source) << source.error().message;
    EXPECT_NE(source->find("#define GBR_HAS_DIRECTIONAL"), std::string::npos);
    EXPECT_EQ(source->find("#define GBR_HAS_POINT"), std::string::npos);
    EXPECT_EQ(source->find("#define GBR_HAS_SPOT"), std::string::npos);
}

TEST(PassSkipping, NoSpecularAnywhereCompilesNoSpecularPath) {
    const FramePlan plan = planOf(baseScene());
    EXPECT_FALSE(plan.features.specular);
    bool explained = false;
    for (const ShaderPathDecision& d : plan.shader_paths)
        if (d.name == "specular") explained = !d.compiled && d.reason.find("k_specular") != std::string::npos;
    EXPECT_TRUE(explained) << plan.explain();
}

TEST(PassSkipping, EachFeatureBringsBackExactlyItsPassOrPath) {
    const Scene base = baseScene();
    const FramePlan plain = planOf(base);

    Scene transparent = base;
    Material glass = transparent.materials[1];
    glass.opacity = 0.5;
    addInstance(transparent, 1, glm::translate(glm::dmat4(1.0), glm::dvec3(0, 0.5, 1)), addMaterial(transparent, glass));
    EXPECT_EQ(changedPasses(plain, planOf(transparent)), std::set<std::string>{"transparency"});
    EXPECT_TRUE(changedPaths(plain, planOf(transparent)).empty());

    Scene outlined = base;
    outlined.image.outline = Outline{};
    EXPECT_EQ(changedPasses(plain, planOf(outlined)), std::set<std::string>{"outline"});
    EXPECT_TRUE(changedPaths(plain, planOf(outlined)).empty());

    Scene point = base;
    Light l;
    l.type = LightType::Point;
    l.position = {0, 1, 1};
    point.lights.push_back(l);
    EXPECT_TRUE(changedPasses(plain, planOf(point)).empty());
    EXPECT_EQ(changedPaths(plain, planOf(point)), std::set<std::string>{"point"});

    Scene spot = base;
    l.type = LightType::Spot;
    spot.lights.push_back(l);
    EXPECT_EQ(changedPaths(plain, planOf(spot)), std::set<std::string>{"spot"});

    Scene shiny = base;
    shiny.materials[1].k_specular = 0.2;
    EXPECT_EQ(changedPaths(plain, planOf(shiny)), std::set<std::string>{"specular"});

    Scene cartoon = base;
    cartoon.materials[1].model = ShadingModel::Toon;
    EXPECT_EQ(changedPaths(plain, planOf(cartoon)), std::set<std::string>{"toon"});

    EXPECT_EQ(changedPaths(plain, planOf(base, {.write_ids = true})), std::set<std::string>{"ids"});
    // A dump brings back the decode pass and nothing else.
    EXPECT_EQ(changedPasses(plain, planOf(base, {.dump = true})), std::set<std::string>{"decode"});
}

// The features a skip removes, present in the scene in a form that contributes nothing: an
// unused-by-intensity light of each type, lights outside the view, k_specular = 0.
Scene sceneWithRemovableWork() {
    Scene s = baseScene();
    Light zero;
    zero.type = LightType::Point;
    zero.position = {0, 1, 1};
    zero.intensity = glm::dvec3(0.0);
    s.lights.push_back(zero);
    Light far_spot;
    far_spot.type = LightType::Spot;
    far_spot.position = {0, 1, 200};  // behind the camera, with a range that ends there
    far_spot.direction = {0, 0, 1};
    far_spot.range = 5.0;
    s.lights.push_back(far_spot);
    return s;
}

TEST(PassSkipping, SkippingChangesNoPixel) {
    const Scene s = sceneWithRemovableWork();
    // Tiled and clustered too: the forced plan also compiles their long light loops
    // (GBR_LONG_LIGHT_LOOPS), which must give the same image as the plain ones.
    for (LightingStrategy strategy : {LightingStrategy::DeferredNaive, LightingStrategy::Forward,
                                      LightingStrategy::Tiled, LightingStrategy::Clustered}) {
        const FrameResult skipped = renderOrFail(s, {.strategy = strategy, .cutoff = 0.0});
        const FrameResult kept = renderOrFail(s, {.strategy = strategy, .cutoff = 0.0, .disable_skips = true});
        // The forced plan really carries the extra work...
        EXPECT_TRUE(kept.plan.features.point && kept.plan.features.spot && kept.plan.features.specular &&
                    kept.plan.features.toon && kept.plan.features.textures);
        EXPECT_TRUE(kept.plan.runs("transparency"));
        EXPECT_EQ(kept.plan.lights.lights.size(), 3u) << "zero-intensity and out-of-view lights kept";
        EXPECT_EQ(skipped.plan.lights.lights.size(), 1u);
        EXPECT_FALSE(skipped.plan.features.point || skipped.plan.features.spot || skipped.plan.features.specular);
        // ...and the image is bit for bit the same (no tolerance: a skipped path adds +0.0 or
        // loops zero times, which leaves every float unchanged).
        ASSERT_EQ(skipped.radiance.pixels.size(), kept.radiance.pixels.size());
        std::size_t differing = 0;
        for (std::size_t i = 0; i < skipped.radiance.pixels.size(); ++i)
            differing += skipped.radiance.pixels[i] != kept.radiance.pixels[i];
        EXPECT_EQ(differing, 0u) << strategyName(strategy);
        EXPECT_GT(skipped.covered_pixels, 500u);
    }
}

// The --stats JSON of the gbr binary records the same plan as data.
TEST(PassSkipping, StatsJsonRecordsThePlan) {
    if (backendUnderTestName() == "osmesa") GTEST_SKIP() << "runs the binary once, under egl";
    const auto dir = std::filesystem::temp_directory_path() / ("gbr-skip-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    auto run = [&](const std::string& scene_json, const std::string& name) {
        const auto scene_path = dir / (name + ".json");
        std::ofstream(scene_path) << scene_json;
        const auto stats = dir / (name + "-stats.json");
        const std::string command = std::string(GBR_BINARY) + " render " + scene_path.string() +
                                    " --size 48x32 --quiet -o " + (dir / (name + ".png")).string() +
                                    " --stats " + stats.string();
        EXPECT_EQ(std::system(command.c_str()), 0) << command;
        std::ifstream in(stats);
        return nlohmann::json::parse(in, nullptr, false);
    };
    const std::string head = R"({"format": "gbr-scene/1",
        "lights": [{"type": "directional", "direction": [0, -1, 0]}],
        "materials": {"m": {"k_specular": 0, "opacity": OPACITY}},
        "objects": [{"mesh": "plane", "material": "m", "scale": [5, 1, 5]}]})";
    auto scene = [&](const char* opacity) {
        std::string s = head;
        s.replace(s.find("OPACITY"), 7, opacity);
        return s;
    };
    const auto opaque = run(scene("1"), "opaque");
    const auto glass = run(scene("0.5"), "glass");
    ASSERT_FALSE(opaque.is_discarded());
    ASSERT_FALSE(glass.is_discarded());
    auto pass = [](const nlohmann::json& stats, const std::string& name) {
        for (const auto& p : stats["passes"])
            if (p["name"] == name) return p;
        return nlohmann::json();
    };
    EXPECT_EQ(pass(opaque, "transparency")["runs"], false);
    EXPECT_EQ(pass(opaque, "transparency")["reason"], "no transparent material");
    EXPECT_FALSE(pass(opaque, "transparency").contains("ms"));
    EXPECT_EQ(pass(glass, "transparency")["runs"], true);
    EXPECT_TRUE(pass(glass, "transparency").contains("ms"));
    EXPECT_TRUE(pass(glass, "transparency")["reads"].is_array());
    for (const auto& a : opaque["gbuffer"]["attachments"]) EXPECT_NE(a["name"], "ids");
    for (const auto& d : opaque["shader_paths"]) {
        if (d["name"] == "point" || d["name"] == "spot" || d["name"] == "specular" || d["name"] == "textures") {
            EXPECT_EQ(d["compiled"], false) << d.dump();
        }
        EXPECT_TRUE(d["reason"].is_string());
    }
    EXPECT_EQ(opaque["shader_variant"], nlohmann::json::array({"GBR_HAS_DIRECTIONAL"}));
    std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace gbr::test

namespace gbr::test {
namespace {

// What the skips save on the built-in showcase, as work rather than time (timings belong to
// `gbr bench`): fewer passes run, fewer shader paths compiled, fewer bytes of targets, and
// not a single pixel different.
TEST(PassSkipping, SkipsSaveWorkOnTheShowcase) {
    Scene s = builtinShowcaseScene();
    s.image.width = 160;
    s.image.height = 90;
    for (LightingStrategy strategy : {LightingStrategy::DeferredNaive, LightingStrategy::Forward}) {
        const FrameResult with = renderOrFail(s, {.strategy = strategy});
        const FrameResult without = renderOrFail(s, {.strategy = strategy, .disable_skips = true});
        auto running = [](const FramePlan& p) {
            return std::count_if(p.passes.begin(), p.passes.end(), [](const PlannedPass& x) { return x.runs; });
        };
        EXPECT_LT(running(with.plan), running(without.plan)) << "the showcase has no transparency to draw";
        EXPECT_LT(with.plan.features.defines().size(), without.plan.features.defines().size());
        if (strategy == LightingStrategy::DeferredNaive) {
            EXPECT_LT(with.target_bytes, without.target_bytes) << "no ids attachment without a reader";
        }
        EXPECT_LE(with.plan.lights.lights.size(), without.plan.lights.lights.size());
        ASSERT_EQ(with.radiance.pixels.size(), without.radiance.pixels.size());
        EXPECT_TRUE(with.radiance.pixels == without.radiance.pixels) << strategyName(strategy);
    }
}

// The renderer lives across frames: a second frame of the same scene at the same size
// allocates no target and no GL object, and gives the same image; a new size reallocates.
TEST(FrameGraph, SteadyFramesAllocateNothingAndResizeReallocates) {
    Scene s = builtinShowcaseScene();
    s.image.width = 96;
    s.image.height = 54;
    Renderer& r = sharedRenderer();
    ASSERT_TRUE(r.setScene(s));
    const RenderOptions o;
    auto first = r.renderFrame(frameInputOf(s), o);
    ASSERT_TRUE(first) << first.error().message;
    const std::size_t allocations = r.targets().allocationCount();
    const long objects = gl::liveObjectsTotal();
    for (int k = 0; k < 3; ++k) {
        auto again = r.renderFrame(frameInputOf(s), o);
        ASSERT_TRUE(again);
        EXPECT_TRUE(again->radiance.pixels == first->radiance.pixels) << "frame " << k;
    }
    EXPECT_EQ(r.targets().allocationCount(), allocations) << "steady frames reuse the pool";
    EXPECT_EQ(gl::liveObjectsTotal(), objects) << "no GL object grows from frame to frame";
    FrameInput bigger = frameInputOf(s);
    bigger.image.width = 120;
    bigger.image.height = 60;
    auto resized = r.renderFrame(bigger, o);
    ASSERT_TRUE(resized);
    EXPECT_GT(r.targets().allocationCount(), allocations);
    EXPECT_EQ(r.targets().width(), 120);
    EXPECT_EQ(resized->radiance.width, 120);
    EXPECT_EQ(resized->radiance.height, 60);
}

}  // namespace
}  // namespace gbr::test
