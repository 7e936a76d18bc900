// The frame graph on plain data (no GL): culling, liveness, the errors a broken declaration
// must raise (never a silent skip), the G-buffer layout description and the shader variants'
// representative set.
#include "frame/frame_plan.h"
#include "frame/gbuffer_layout.h"
#include "frame/pass_graph.h"
#include "frame/shader_variant.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <set>
#include <stdexcept>

namespace gbr {
namespace {

// An execute that is never run: these graphs are only compiled.
Result<void> noWork(PassResources&) { return {}; }

PassDeclaration pass(std::string name, std::vector<std::string> reads, std::vector<std::string> writes,
                     bool enabled = true, std::string reason = "test") {
    PassDeclaration p{.name = std::move(name), .reads = std::move(reads), .writes = writes,
                      .enabled = enabled, .reason = std::move(reason), .execute = noWork};
    for (const std::string& w : writes) p.creates.push_back({w, TextureDesc{}});
    return p;
}

TEST(PassGraph, CullsWhatNobodyReadsAndExplainsMissingInputs) {
    PassGraph g;
    g.addInput("in", true);
    g.addInput("absent", false, "no such thing in the scene");
    g.addPass(pass("a", {"in"}, {"x", "unused"}, true, "makes x"));
    g.addPass(pass("dead", {"in"}, {"y"}, true, "makes y, which nobody reads"));
    g.addPass(pass("wants-absent", {"absent", "x"}, {"out"}, true, "needs the absent input"));
    PassDeclaration b = pass("b", {"x"}, {}, true, "writes out");
    b.writes = {"out"};  // created by wants-absent, which does not run
    g.addPass(b);
    g.addPass(pass("disabled", {"x"}, {"z"}, false, "turned off"));
    PassDeclaration needs_z = pass("needs-z", {"z"}, {}, true, "needs z");
    needs_z.writes = {"out"};
    g.addPass(needs_z);
    g.addOutput("out");
    ASSERT_TRUE(g.compile());
    EXPECT_TRUE(g.runs("a"));
    EXPECT_FALSE(g.runs("dead"));
    EXPECT_FALSE(g.runs("wants-absent"));
    EXPECT_TRUE(g.runs("b"));
    EXPECT_FALSE(g.runs("disabled"));
    EXPECT_FALSE(g.runs("needs-z"));
    EXPECT_EQ(g.passes()[1].reason, "nothing reads what it writes (y)");
    EXPECT_EQ(g.passes()[2].reason, "no such thing in the scene");
    EXPECT_EQ(g.passes()[5].reason, "needs z, but disabled is skipped (turned off)");
    EXPECT_TRUE(g.live("x"));
    EXPECT_FALSE(g.live("unused"));
    EXPECT_FALSE(g.live("y"));
}

TEST(PassGraph, SideEffectPassesRunAndKeepTheirInputsAlive) {
    PassGraph g;
    g.addInput("in", true);
    g.addPass(pass("make", {"in"}, {"image"}));
    PassDeclaration readback{.name = "readback", .reads = {"image"}, .side_effect = true, .execute = noWork};
    g.addPass(readback);
    ASSERT_TRUE(g.compile());
    EXPECT_TRUE(g.runs("readback"));
    EXPECT_TRUE(g.runs("make"));
    EXPECT_TRUE(g.live("image"));
    // Without the side effect nothing consumes the image and both are culled.
    PassGraph h;
    h.addInput("in", true);
    h.addPass(pass("make", {"in"}, {"image"}));
    readback.side_effect = false;
    h.addPass(readback);
    ASSERT_TRUE(h.compile());
    EXPECT_FALSE(h.runs("make"));
    EXPECT_FALSE(h.live("image"));
}

TEST(PassGraph, AnUnknownPassIsAnErrorNotASilentNo) {
    PassGraph g;
    g.addInput("in", true);
    g.addPass(pass("a", {"in"}, {"x"}));
    g.addOutput("x");
    ASSERT_TRUE(g.compile());
    EXPECT_THROW((void)g.runs("no-such-pass"), std::logic_error);
    FramePlan plan;
    EXPECT_THROW((void)plan.runs("no-such-pass"), std::logic_error);
}

// Each broken declaration is refused by compile() with a message naming the pass and the
// resource, instead of quietly skipping work.
TEST(PassGraph, BrokenDeclarationsAreErrors) {
    struct Case {
        const char* what;
        std::function<void(PassGraph&)> declare;
        const char* message;
    };
    const Case cases[] = {
        {"read before anything writes it",
         [](PassGraph& g) { g.addPass(pass("reader", {"never-written"}, {"x"})); },
         "reads 'never-written'"},
        {"read of a resource written only later",
         [](PassGraph& g) {
             g.addPass(pass("early", {"late"}, {"x"}));
             g.addPass(pass("writer", {"in"}, {"late"}));
         },
         "reads 'late'"},
        {"no execute function",
         [](PassGraph& g) {
             PassDeclaration p = pass("lazy", {"in"}, {"x"});
             p.execute = nullptr;
             g.addPass(p);
         },
         "has no execute function"},
        {"two passes of one name",
         [](PassGraph& g) {
             g.addPass(pass("twin", {"in"}, {"x"}));
             g.addPass(pass("twin", {"in"}, {"y"}));
         },
         "declared twice"},
        {"write nothing creates",
         [](PassGraph& g) {
             PassDeclaration p = pass("writer", {"in"}, {});
             p.writes = {"nowhere"};
             g.addPass(p);
         },
         "writes 'nowhere'"},
        {"created by two enabled passes",
         [](PassGraph& g) {
             g.addPass(pass("one", {"in"}, {"x"}, true));
             g.addPass(pass("two", {"in"}, {"x"}, true));
         },
         "creates 'x' again"},
        {"output never written", [](PassGraph& g) { g.addOutput("ghost"); }, "'ghost' is never written"},
    };
    for (const Case& c : cases) {
        PassGraph g;
        g.addInput("in", true);
        c.declare(g);
        const auto result = g.compile();
        ASSERT_FALSE(result) << c.what;
        EXPECT_NE(result.error().message.find(c.message), std::string::npos) << c.what << ": " << result.error().message;
    }
}

TEST(PassGraph, AlternativeCreatorsOfOneResourceAreFineWhenOneIsEnabled) {
    PassGraph g;
    g.addInput("in", true);
    g.addPass(pass("gbuffer-depth", {"in"}, {"depth"}, false, "strategy without a G-buffer"));
    g.addPass(pass("own-depth", {"in"}, {"depth"}, true));
    g.addOutput("depth");
    ASSERT_TRUE(g.compile());
    EXPECT_FALSE(g.runs("gbuffer-depth"));
    EXPECT_TRUE(g.runs("own-depth"));
}

TEST(PassGraph, ResourceBytesFollowTheDescriptor) {
    EXPECT_EQ(resourceBytes(TextureDesc{PixelFormat::RGBA32F}, 160, 90), 160u * 90u * 16u);
    EXPECT_EQ(resourceBytes(TextureDesc{.format = PixelFormat::RGBA32F, .layers = 5}, 10, 10), 10u * 10u * 16u * 5u);
    EXPECT_EQ(resourceBytes(TextureDesc{.format = PixelFormat::Depth32F, .scale = 0.5}, 100, 50), 50u * 25u * 4u);
    EXPECT_EQ(resourceBytes(BufferDesc{16, 1000}, 1920, 1080), 16000u);
    EXPECT_EQ(describeResource(TextureDesc{.format = PixelFormat::RGBA32F, .layers = 5}), "5 x RGBA32F");
}

TEST(GBufferLayout, FullLayoutIsTheAccuracyBaseline) {
    const GBufferLayout& full = gbufferLayout(GBufferLayoutKind::Full);
    // 3 x RGBA32F + depth = 52 bytes; ids and emission only when asked for.
    EXPECT_EQ(bytesPerPixel(full.present(false, false)), 52);
    EXPECT_EQ(bytesPerPixel(full.present(true, false)), 60);
    EXPECT_EQ(bytesPerPixel(full.present(true, true)), 76);
    EXPECT_EQ(full.present(false, false).back().name, kDepthAttachment) << "depth comes last";
    EXPECT_EQ(full.attachment("depth").resource(), "depth") << "shared with forward's depth";
    EXPECT_EQ(full.attachment("normal").resource(), "gbuffer.normal");
    EXPECT_THROW((void)full.attachment("no-such"), std::logic_error);
}

TEST(GBufferLayout, LocationsAndUnitsAreDistinctAndBecomeDefines) {
    const GBufferLayout& full = gbufferLayout(GBufferLayoutKind::Full);
    std::set<int> locations, units;
    for (const GBufferAttachment& a : full.attachments) {
        if (a.location >= 0) {
            EXPECT_TRUE(locations.insert(a.location).second) << a.name;
        }
        if (a.unit >= 0) {
            EXPECT_TRUE(units.insert(a.unit).second) << a.name;
        }
    }
    const auto defines = full.defines();
    const std::set<std::string> set(defines.begin(), defines.end());
    EXPECT_TRUE(set.contains("GBR_GBUFFER_FULL"));
    EXPECT_TRUE(set.contains("GBR_GBUFFER_POSITION_LOCATION 0"));
    EXPECT_TRUE(set.contains("GBR_GBUFFER_IDS_LOCATION 3"));
    EXPECT_TRUE(set.contains("GBR_GBUFFER_DEPTH_UNIT 4"));
}

TEST(ShaderVariants, RepresentativeSetCoversEveryFlagAloneAndWithEverythingElse) {
    const auto set = representativeShaderFeatures();
    // Every flag is on somewhere with all others off, and off somewhere with all others on.
    ShaderFeatures all;
    for (bool* f : {&all.directional, &all.point, &all.spot, &all.specular, &all.toon, &all.textures,
                    &all.normal_maps, &all.emissive_textures, &all.metallic_roughness_textures,
                    &all.write_ids, &all.write_terms, &all.long_light_loops})
        *f = true;
    const auto flags = all.defines();
    for (const std::string& flag : flags) {
        bool alone = false, all_but = false;
        for (const ShaderFeatures& f : set) {
            const auto d = f.defines();
            alone |= d.size() == 1 && d[0] == flag;
            all_but |= d.size() == flags.size() - 1 && std::find(d.begin(), d.end(), flag) == d.end();
        }
        EXPECT_TRUE(alone) << flag;
        EXPECT_TRUE(all_but) << flag;
    }
    // Enumerated values appear in the prelude, not among the flags.
    ShaderFeatures tiled;
    tiled.tile_size = 16;
    const auto prelude = tiled.preludeDefines();
    EXPECT_NE(std::find(prelude.begin(), prelude.end(), "GBR_TILE_SIZE 16"), prelude.end());
    EXPECT_NE(std::find(prelude.begin(), prelude.end(), "GBR_GBUFFER_FULL"), prelude.end());
    EXPECT_TRUE(tiled.defines().empty());
    EXPECT_LT(set.size(), std::size_t(1) << flags.size()) << "far fewer than all combinations";
    // Every G-buffer layout is in the set, each with every flag set.
    for (GBufferLayoutKind layout : gbufferLayoutKinds())
        EXPECT_EQ(std::count_if(set.begin(), set.end(), [&](const ShaderFeatures& f) { return f.gbuffer == layout; }),
                  std::ptrdiff_t(set.size() / gbufferLayoutKinds().size()))
            << gbufferLayoutName(layout);
}

}  // namespace
}  // namespace gbr
