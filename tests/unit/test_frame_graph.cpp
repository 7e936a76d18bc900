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
    g.addPass(pass("wants-absent", {"absent", "x"}, {"w"}, true, "needs the absent input"));
    g.addPass(pass("b", {"x"}, {"out"}, true, "writes out"));
    g.addPass(pass("disabled", {"x"}, {"z"}, false, "turned off"));
    PassDeclaration needs_z = pass("needs-z", {"z"}, {}, true, "needs z");
    needs_z.modifies = {{"out", "out@z"}};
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
        {"a write of another's resource without a declared modification",
         [](PassGraph& g) {
             PassDeclaration p = pass("sneaky", {"in"}, {});
             p.writes = {"in"};
             g.addPass(p);
         },
         "writes 'in', which it neither creates nor declares as a modification"},
        {"one version modified by two passes",
         [](PassGraph& g) {
             PassDeclaration a = pass("blend", {}, {});
             a.modifies = {{"in", "in@blend"}};
             PassDeclaration b = pass("outline", {}, {});
             b.modifies = {{"in", "in@outline"}};
             g.addPass(a);
             g.addPass(b);
         },
         "modifies 'in', which another pass modifies too"},
        {"a cycle",
         [](PassGraph& g) {
             g.addPass(pass("a", {"b-out"}, {"a-out"}));
             g.addPass(pass("b", {"a-out"}, {"b-out"}));
         },
         "cycle"},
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

// A pass that blends into the lit image declares that it reads one version and writes the
// next; the order follows from those declarations, whatever order the passes were added in.
PassDeclaration modifier(std::string name, std::string input, std::string output, bool enabled = true) {
    PassDeclaration p = pass(std::move(name), {}, {}, enabled);
    p.modifies = {{std::move(input), std::move(output)}};
    return p;
}

TEST(PassGraph, TheOrderFollowsFromDeclarationsNotFromInsertion) {
    PassGraph g;
    g.addInput("in", true);
    PassDeclaration readback = pass("readback", {"lit@outline"}, {});
    readback.side_effect = true;
    g.addPass(readback);
    g.addPass(modifier("outline", "lit@transparency", "lit@outline"));
    g.addPass(modifier("transparency", "lit", "lit@transparency"));
    // Reads the lit image before transparency changes its texels (write after read).
    PassDeclaration probe = pass("probe", {"lit"}, {});
    probe.side_effect = true;
    g.addPass(probe);
    g.addPass(pass("lighting", {"in"}, {"lit"}));
    ASSERT_TRUE(g.compile());
    std::vector<std::string> order;
    for (const GraphPass& p : g.passes()) order.push_back(p.declaration.name);
    EXPECT_EQ(order, (std::vector<std::string>{"lighting", "probe", "transparency", "outline", "readback"}));
    for (const GraphPass& p : g.passes()) EXPECT_TRUE(p.runs) << p.declaration.name;
    EXPECT_EQ(g.physicalName("lit@outline"), "lit") << "every version is the lit image's texels";
    EXPECT_EQ(g.physicalName("lit"), "lit");
    EXPECT_TRUE(g.live("lit"));
    EXPECT_EQ(g.allocatedResources(), (std::vector<std::string>{"lit"})) << "versions allocate nothing";
    ASSERT_NE(g.descriptor("lit@transparency"), nullptr);
    EXPECT_EQ(versionName(resource::kRadiance, "transparency"), resource::kBlendedRadiance);
    EXPECT_EQ(versionName(resource::kRadiance, "outline"), resource::kFinalRadiance);
}

// A modification that does not run leaves its input as it was: the version it would have
// written is its input, so readers downstream run whichever optional passes ran.
TEST(PassGraph, ASkippedModificationForwardsItsInput) {
    PassGraph g;
    g.addInput("in", true);
    g.addPass(pass("lighting", {"in"}, {"lit"}));
    g.addPass(modifier("transparency", "lit", "lit@transparency", false));
    g.addPass(modifier("outline", "lit@transparency", "lit@outline"));
    PassDeclaration readback = pass("readback", {"lit@outline"}, {});
    readback.side_effect = true;
    g.addPass(readback);
    ASSERT_TRUE(g.compile());
    EXPECT_TRUE(g.runs("lighting"));
    EXPECT_FALSE(g.runs("transparency"));
    EXPECT_TRUE(g.runs("outline")) << "reads the forwarded lit image";
    EXPECT_TRUE(g.runs("readback"));
    // Nothing reads the final version: the outline is culled, the lighting still runs for
    // a reader of the forwarded version.
    PassGraph h;
    h.addInput("in", true);
    h.addPass(pass("lighting", {"in"}, {"lit"}));
    h.addPass(modifier("transparency", "lit", "lit@transparency", false));
    h.addPass(modifier("outline", "lit@transparency", "lit@outline"));
    PassDeclaration early = pass("early-readback", {"lit@transparency"}, {});
    early.side_effect = true;
    h.addPass(early);
    ASSERT_TRUE(h.compile());
    EXPECT_TRUE(h.runs("lighting"));
    EXPECT_FALSE(h.runs("outline"));
    EXPECT_TRUE(h.runs("early-readback"));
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
    const TextureDesc terms{.format = PixelFormat::RGBA32F, .kind = TextureKind::Texture2DArray, .layers = 5};
    EXPECT_EQ(resourceBytes(terms, 10, 10), 10u * 10u * 16u * 5u);
    EXPECT_EQ(resourceBytes(TextureDesc{.format = PixelFormat::Depth32F, .scale = 0.5}, 100, 50), 50u * 25u * 4u);
    EXPECT_EQ(resourceBytes(BufferDesc{16, 1000}, 1920, 1080), 16000u);
    EXPECT_EQ(describeResource(terms), "2D array of 5 x RGBA32F");
}

// Absolute sizes ignore the frame; cubes count six faces; mip chains add a level's quarter
// each (down to 1 texel per side, never 0).
TEST(PassGraph, FixedSizeCubeArrayAndMipBytesAreCountedWhole) {
    const TextureDesc spot{.format = PixelFormat::Depth32F, .width = 1024, .height = 512};
    EXPECT_EQ(resourceBytes(spot, 160, 90), 1024u * 512u * 4u);
    EXPECT_EQ(resourceBytes(spot, 3840, 2160), 1024u * 512u * 4u) << "the frame size does not enter";
    const TextureDesc cube{.format = PixelFormat::R32F, .width = 256, .height = 256, .kind = TextureKind::CubeMap};
    EXPECT_EQ(resourceBytes(cube, 1, 1), 6u * 256u * 256u * 4u);
    const TextureDesc cubes{.format = PixelFormat::R32F, .width = 64, .height = 64, .kind = TextureKind::CubeMapArray,
                            .layers = 3};
    EXPECT_EQ(resourceBytes(cubes, 1, 1), 18u * 64u * 64u * 4u);
    EXPECT_EQ(cubes.images(), 18);
    // 8x2 with 4 levels: 8x2 + 4x1 + 2x1 + 1x1 texels.
    const TextureDesc mips{.format = PixelFormat::RGBA8, .width = 8, .height = 2, .levels = 4};
    EXPECT_EQ(resourceBytes(mips, 1, 1), (16u + 4u + 2u + 1u) * 4u);
    const TextureDesc cascades{.format = PixelFormat::Depth32F, .width = 2048, .height = 2048,
                               .kind = TextureKind::Texture2DArray, .layers = 4, .lifetime = Lifetime::Persistent};
    EXPECT_EQ(describeResource(cascades), "2D array of 4 x 2048x2048 DEPTH32F, persistent");
    EXPECT_EQ(describeResource(cube), "cube 256x256 R32F");
    EXPECT_EQ(describeResource(mips), "8x2 RGBA8, 4 levels");
    EXPECT_TRUE(isPersistent(cascades));
    EXPECT_FALSE(isFrameRelative(cascades));
    EXPECT_TRUE(isFrameRelative(TextureDesc{}));
    EXPECT_FALSE(isFrameRelative(BufferDesc{4, 4})) << "a buffer's size is its own";
    const TextureExtent half = textureExtent(TextureDesc{.scale = 0.5}, 3, 3);
    EXPECT_EQ(half.width, 1);
    EXPECT_EQ(half.height, 1);
}

// A descriptor no GL texture can have is a programmer error the graph reports by name.
TEST(PassGraph, ImpossibleTextureDescriptorsAreDeclarationErrors) {
    struct Case {
        TextureDesc desc;
        const char* message;
    };
    const Case cases[] = {
        {{.width = 64, .height = 32, .kind = TextureKind::CubeMap}, "not square"},
        {{.kind = TextureKind::CubeMap}, "not square"},  // frame-relative cubes: faces need a fixed side
        {{.layers = 2}, "2 layers on a 2D texture"},
        {{.width = 4, .height = 4, .levels = 4}, "4 mip levels where 4x4 has 3"},
        {{.scale = 0.0}, "not positive"},
        {{.kind = TextureKind::Texture2DArray, .layers = 0}, "fewer than one layer"},
        {{.levels = 0}, "fewer than one mip level"},
    };
    auto compileMaking = [](const TextureDesc& desc) {  // one pass creating "map" from desc
        PassGraph g;
        g.addInput("in", true);
        PassDeclaration d = pass("maker", {"in"}, {"map"}, true);
        d.creates = {{"map", desc}};
        g.addPass(std::move(d));
        g.addOutput("map");
        return g.compile();
    };
    for (const Case& c : cases) {
        const auto result = compileMaking(c.desc);
        ASSERT_FALSE(result) << c.message;
        EXPECT_NE(result.error().message.find("'map'"), std::string::npos) << result.error().message;
        EXPECT_NE(result.error().message.find(c.message), std::string::npos) << result.error().message;
    }
    // The same graph with a possible descriptor compiles (the cases fail for their descriptor).
    EXPECT_TRUE(compileMaking(TextureDesc{.width = 4, .height = 4, .kind = TextureKind::CubeMap, .levels = 3}));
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
    // The flags come from the one table that makes them, so a new flag is covered unasked.
    ShaderFeatures all;
    for (const ShaderFeatureFlag& flag : kShaderFeatureFlags) all.*(flag.member) = true;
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
