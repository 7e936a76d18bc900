// The frame graph on a real context: a compute pass writing a storage buffer that the graph
// allocated from a descriptor, read by a later pass after the pass's memory barrier; GL objects
// counted per kind, so a renderer's lifetime and a run of frames leak nothing.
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
