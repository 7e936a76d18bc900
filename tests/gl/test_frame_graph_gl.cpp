// The frame graph on a real context: a compute pass writing a storage buffer that the graph
// allocated from a descriptor, read by a later pass after the pass's memory barrier; textures
// of every kind with one layer or face attached at a time; persistent targets that survive a
// resize with their texels; the GL limits checked per descriptor; GL objects counted per kind,
// so a renderer's lifetime and a run of frames leak nothing.
#include "support/gl_test_support.h"
#include "frame/display_view.h"
#include "frame/scene_box.h"

#include "frame/pass_graph.h"
#include "gl/object.h"
#include "gl/program.h"
#include "passes/target_pool.h"
#include "scene/scene_loader.h"

#include <numeric>

namespace gbr::test {
namespace {

// Each invocation i writes i * i into the buffer; 4 work groups of 64.
constexpr const char* kSquares = R"(#version 450 core
layout(local_size_x = 64) in;
layout(std430, binding = 3) writeonly buffer Out { uint values[]; };
void main() { uint i = gl_GlobalInvocationID.x; values[i] = i * i; }
)";

TEST(FrameGraphGl, ComputePassFillsAStorageBufferTheGraphAllocated) {
    sharedRenderer();  // makes the context
    auto program = gl::Program::buildCompute("squares", {GL_COMPUTE_SHADER, "squares.comp", kSquares});
    ASSERT_TRUE(program) << program.error().message;
    constexpr std::size_t kCount = 256;
    std::vector<std::uint32_t> read;
    PassGraph graph;
    graph.addInput("in", true);
    graph.addPass({.name = "squares",
                   .reads = {"in"},
                   .writes = {"values"},
                   .creates = {{"values", BufferDesc{sizeof(std::uint32_t), kCount}}},
                   .reason = "compute",
                   .execute = [&](PassResources& res) -> Result<void> {
                       res.buffer("values").bindBase(GL_SHADER_STORAGE_BUFFER, 3);
                       program->dispatch(kCount / 64, 1, 1, GL_BUFFER_UPDATE_BARRIER_BIT);
                       return {};
                   }});
    graph.addPass({.name = "read",
                   .reads = {"values"},
                   .side_effect = true,
                   .execute = [&](PassResources& res) -> Result<void> {
                       read.resize(kCount);
                       glGetNamedBufferSubData(res.buffer("values").id(), 0, GLsizeiptr(kCount * 4), read.data());
                       return {};
                   }});
    ASSERT_TRUE(graph.compile());
    TargetPool pool;
    ASSERT_TRUE(pool.allocate(graph, 16, 16));
    EXPECT_EQ(pool.allocatedBytes(), kCount * 4);
    for (const GraphPass& p : graph.passes()) {
        ASSERT_TRUE(p.runs) << p.declaration.name;
        PassResources res(pool, p.declaration);
        ASSERT_TRUE(p.declaration.execute(res));
    }
    ASSERT_EQ(read.size(), kCount);
    for (std::size_t i = 0; i < kCount; ++i) EXPECT_EQ(read[i], i * i) << i;
    // A pass may only touch what it declared.
    PassResources other(pool, graph.passes()[0].declaration);
    EXPECT_THROW((void)other.texture("not-declared"), std::logic_error);
}

// A graph of one pass that creates `resources` and has a side effect (so it runs).
PassGraph graphCreating(std::vector<ResourceCreation> resources) {
    PassGraph graph;
    PassDeclaration d{.name = "maker", .side_effect = true,
                      .execute = [](PassResources&) -> Result<void> { return {}; }};
    for (const ResourceCreation& c : resources) d.writes.push_back(c.name);
    d.creates = std::move(resources);
    graph.addPass(std::move(d));
    EXPECT_TRUE(graph.compile());
    return graph;
}

// Texels of one image (layer or face) of `texture` at `level`, as floats.
std::vector<float> imageTexels(const gl::Texture& texture, int layer, int level, GLenum format, int components) {
    const int w = std::max(1, texture.width() >> level), h = std::max(1, texture.height() >> level);
    std::vector<float> out(std::size_t(w * h * components));
    glGetTextureSubImage(texture.id(), level, 0, 0, layer, w, h, 1, format, GL_FLOAT,
                         GLsizei(out.size() * sizeof(float)), out.data());
    return out;
}

// Each layer of a 2D array, each face of a cube at mip level 1 and one face of a depth cube
// array is attached alone and cleared to its own value; reading every image back shows each
// got its value and no other image was touched.
TEST(FrameGraphGl, PassesAttachOneLayerOrOneFaceOfEveryTextureKind) {
    sharedRenderer();
    const PassGraph graph = graphCreating({
        {"array", TextureDesc{.format = PixelFormat::R32F, .width = 8, .height = 4,
                              .kind = TextureKind::Texture2DArray, .layers = 3}},
        {"cube", TextureDesc{.format = PixelFormat::R32F, .width = 8, .height = 8, .kind = TextureKind::CubeMap,
                             .levels = 2}},
        {"depth-cubes", TextureDesc{.format = PixelFormat::Depth32F, .width = 4, .height = 4,
                                    .kind = TextureKind::CubeMapArray, .layers = 2}},
    });
    TargetPool pool;
    ASSERT_TRUE(pool.allocate(graph, 16, 16));
    EXPECT_EQ(pool.allocatedBytes(), 8u * 4u * 3u * 4u + 6u * (64u + 16u) * 4u + 12u * 16u * 4u);
    EXPECT_EQ(pool.layers("array"), 3);
    EXPECT_EQ(pool.layers("cube"), 6);
    EXPECT_EQ(pool.layers("depth-cubes"), 12);
    EXPECT_EQ(pool.wholeTexture("cube").target(), GLenum(GL_TEXTURE_CUBE_MAP));
    PassResources res(pool, graph.passes()[0].declaration);
    auto clearColor = [&](const AttachmentRef& ref, float value) {
        auto fb = res.framebuffer({ref}, AttachmentRef(""));
        ASSERT_TRUE(fb) << fb.error().message;
        const float color[4] = {value, 0.0f, 0.0f, 0.0f};
        glClearNamedFramebufferfv((*fb)->id(), GL_COLOR, 0, color);
    };
    for (int layer = 0; layer < 3; ++layer) clearColor(AttachmentRef("array", layer), float(layer + 1));
    for (int face = 0; face < 6; ++face) clearColor(AttachmentRef("cube", face, 1), float(10 + face));
    glDepthMask(GL_TRUE);  // clears honour the write mask an earlier draw may have left off
    auto depth_fb = res.framebuffer(std::vector<AttachmentRef>{}, AttachmentRef("depth-cubes", 9));
    ASSERT_TRUE(depth_fb) << depth_fb.error().message;
    const float depth = 0.25f;
    glClearNamedFramebufferfv((*depth_fb)->id(), GL_DEPTH, 0, &depth);
    ASSERT_STREQ(gl::takeGlError(), "");

    for (int layer = 0; layer < 3; ++layer)
        for (float v : imageTexels(pool.wholeTexture("array"), layer, 0, GL_RED, 1)) ASSERT_EQ(v, float(layer + 1));
    for (int face = 0; face < 6; ++face)
        for (float v : imageTexels(pool.wholeTexture("cube"), face, 1, GL_RED, 1)) ASSERT_EQ(v, float(10 + face));
    // A 2D view samples (and reads back) as its image: face 4's view at level 1.
    for (float v : imageTexels(pool.texture("cube", 4), 0, 1, GL_RED, 1)) ASSERT_EQ(v, 14.0f);
    const auto& cubes = pool.wholeTexture("depth-cubes");
    for (float v : imageTexels(cubes, 9, 0, GL_DEPTH_COMPONENT, 1)) ASSERT_EQ(v, 0.25f);
    // Storage starts undefined, so only "not 0.25" can be asked of the other faces after
    // clearing them to 1 through another face's framebuffer first.
    auto other = res.framebuffer(std::vector<AttachmentRef>{}, AttachmentRef("depth-cubes", 3));
    ASSERT_TRUE(other);
    const float one = 1.0f;
    glClearNamedFramebufferfv((*other)->id(), GL_DEPTH, 0, &one);
    for (float v : imageTexels(cubes, 3, 0, GL_DEPTH_COMPONENT, 1)) ASSERT_EQ(v, 1.0f);
    for (float v : imageTexels(cubes, 9, 0, GL_DEPTH_COMPONENT, 1)) ASSERT_EQ(v, 0.25f) << "face 9 kept its value";
}

// A persistent fixed-size target keeps its GL storage and texels across a resize and across
// frames that do not declare it; the transient frame-sized one is made again; marking the
// persistent one stale invalidates its contents without freeing it.
TEST(FrameGraphGl, PersistentTargetsSurviveResizesWithTheirTexels) {
    sharedRenderer();
    const ResourceCreation shadow{"shadow", TextureDesc{.format = PixelFormat::R32F, .width = 16, .height = 16,
                                                        .lifetime = Lifetime::Persistent}};
    const ResourceCreation frame_target{"frame", TextureDesc{.format = PixelFormat::RGBA32F}};
    const PassGraph both = graphCreating({shadow, frame_target});
    TargetPool pool;
    ASSERT_TRUE(pool.allocate(both, 32, 18));
    EXPECT_EQ(pool.allocationCount(), 2u);
    EXPECT_FALSE(pool.contentsValid("shadow")) << "new storage holds nothing yet";
    {
        PassResources res(pool, both.passes()[0].declaration);
        auto fb = res.framebuffer({AttachmentRef("shadow")}, AttachmentRef(""));
        ASSERT_TRUE(fb);
        const float seven[4] = {7.0f, 0.0f, 0.0f, 0.0f};
        glClearNamedFramebufferfv((*fb)->id(), GL_COLOR, 0, seven);
        pool.markWritten("shadow");
    }
    EXPECT_TRUE(pool.contentsValid("shadow"));
    const GLuint shadow_id = pool.texture("shadow").id();

    ASSERT_TRUE(pool.allocate(both, 64, 36));  // resized: only the frame-sized target is made again
    EXPECT_EQ(pool.allocationCount(), 3u);
    EXPECT_EQ(pool.texture("frame").width(), 64);
    EXPECT_EQ(pool.texture("shadow").id(), shadow_id);
    EXPECT_TRUE(pool.contentsValid("shadow"));
    for (float v : imageTexels(pool.texture("shadow"), 0, 0, GL_RED, 1)) ASSERT_EQ(v, 7.0f);

    const PassGraph without = graphCreating({frame_target});  // a frame that does not declare it
    ASSERT_TRUE(pool.allocate(without, 64, 36));
    EXPECT_TRUE(pool.has("shadow")) << "an owner's persistent target outlives frames that skip it";
    EXPECT_EQ(pool.allocatedBytes(), 16u * 16u * 4u + 64u * 36u * 16u);
    ASSERT_TRUE(pool.allocate(both, 64, 36));
    EXPECT_EQ(pool.allocationCount(), 3u) << "nothing made again";
    pool.markStale("shadow");
    EXPECT_FALSE(pool.contentsValid("shadow"));
    EXPECT_EQ(pool.texture("shadow").id(), shadow_id) << "stale is not freed";

    // Declared with another descriptor: released and made again.
    const ResourceCreation bigger{"shadow", TextureDesc{.format = PixelFormat::R32F, .width = 32, .height = 32,
                                                        .lifetime = Lifetime::Persistent}};
    ASSERT_TRUE(pool.allocate(graphCreating({bigger, frame_target}), 64, 36));
    EXPECT_EQ(pool.allocationCount(), 4u);
    EXPECT_EQ(pool.texture("shadow").width(), 32);
}

// Every descriptor is checked against gbr's byte budget and the GL limits before anything is
// allocated, fixed-size ones included, and the message names the resource.
TEST(FrameGraphGl, LimitsAreCheckedForEveryDescriptor) {
    sharedRenderer();
    GLint max_side = 0, max_cube = 0;
    glGetIntegerv(GL_MAX_TEXTURE_SIZE, &max_side);
    glGetIntegerv(GL_MAX_CUBE_MAP_TEXTURE_SIZE, &max_cube);
    TargetPool pool;
    auto wide = pool.allocate(
        graphCreating({{"wide-map", TextureDesc{.format = PixelFormat::R32F, .width = max_side + 1, .height = 1}}}),
        16, 16);
    ASSERT_FALSE(wide);
    EXPECT_NE(wide.error().message.find("'wide-map'"), std::string::npos) << wide.error().message;
    EXPECT_NE(wide.error().message.find("largest texture side"), std::string::npos) << wide.error().message;
    auto cube = pool.allocate(graphCreating({{"cube-map", TextureDesc{.format = PixelFormat::R32F,
                                                                      .width = max_cube + 1, .height = max_cube + 1,
                                                                      .kind = TextureKind::CubeMap}}}),
                              16, 16);
    ASSERT_FALSE(cube);
    EXPECT_NE(cube.error().message.find("cube-map texture side"), std::string::npos) << cube.error().message;
    // 16 layers of 16384^2 x 4 B (1 GiB each): 16 GiB, over the 12 GiB budget.
    auto heavy = pool.allocate(graphCreating({{"cascades", TextureDesc{.format = PixelFormat::Depth32F,
                                                                       .width = 16384, .height = 16384,
                                                                       .kind = TextureKind::Texture2DArray,
                                                                       .layers = 16}}}),
                               16, 16);
    ASSERT_FALSE(heavy);
    EXPECT_NE(heavy.error().message.find("more than gbr allows"), std::string::npos) << heavy.error().message;
    EXPECT_EQ(pool.allocationCount(), 0u) << "refused before any allocation";
    EXPECT_STREQ(gl::takeGlError(), "");
}

// A renderer releases every GL object it made; frames of every strategy on both G-buffer
// layouts, a dump, and the viewer's frames (tonemap and present into a captured display
// target, a G-buffer view and the light-count view), at one size, make no new objects after
// the first of each kind.
TEST(FrameGraphGl, RendererLeaksNoGlObjects) {
    sharedRenderer();
    const long before = gl::liveObjectsTotal();
    Scene s = builtinShowcaseScene();
    s.image.width = 64;
    s.image.height = 36;
    {
        Renderer renderer;
        ASSERT_TRUE(renderer.setScene(s));
        std::vector<RenderOptions> variants;
        for (LightingStrategy strategy : kStrategies)
            for (GBufferLayoutKind layout : {GBufferLayoutKind::Full, GBufferLayoutKind::Compact})
                variants.push_back({.strategy = strategy, .gbuffer = layout});
        variants.push_back({.strategy = LightingStrategy::DeferredNaive, .dump = true});
        const DisplayMapping mapping = displayMappingFor(sceneBox(s), s.camera, s.lights.size());
        for (DisplayView view : {DisplayView::Final, DisplayView::Normals, DisplayView::LightCount}) {
            RenderOptions o{.strategy = LightingStrategy::Clustered, .dump = displayViewNeedsGBuffer(view)};
            o.display = DisplayOutput{.view = view, .mapping = mapping, .to_window = false, .capture = true};
            variants.push_back(o);
        }
        for (const RenderOptions& o : variants) {
            const std::string what = std::string(strategyName(o.strategy)) + "/" + gbufferLayoutName(o.gbuffer) +
                                     (o.dump ? " dump" : "") + (o.display ? " display" : "");
            ASSERT_TRUE(renderer.renderFrame(frameInputOf(s), o)) << what;  // first: programs, targets
            const long steady = gl::liveObjectsTotal();
            for (int k = 0; k < 3; ++k) ASSERT_TRUE(renderer.renderFrame(frameInputOf(s), o)) << what;
            EXPECT_EQ(gl::liveObjectsTotal(), steady) << what << ": objects grow frame to frame";
        }
        EXPECT_GT(gl::liveObjectsTotal(), before);
    }
    EXPECT_EQ(gl::liveObjectsTotal(), before) << "the destroyed renderer left GL objects alive";
}

}  // namespace
}  // namespace gbr::test
