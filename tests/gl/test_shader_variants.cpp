// A representative set of shader variants (each flag alone and with everything else, under
// every G-buffer layout and tile size: frame/shader_variant.h) compiles offline with
// glslangValidator (the Khronos reference front end, independent of the driver), and the
// binding points shared by GLSL and C++ agree. Needs no context; runs once (under egl).
#include "support/gl_test_support.h"

#include "gl/shader_source.h"
#include "passes/bindings.h"
#include "frame/shader_variant.h"
#include "util/resources.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <vector>

namespace gbr::test {
namespace {

void skipUnlessEgl() {
    if (backendUnderTestName() == "osmesa") GTEST_SKIP() << "backend-independent: runs under egl only";
}

struct Stage {
    const char* file;
    const char* glslang_stage;
};
constexpr Stage kStages[] = {
    {"geometry.vert", "vert"}, {"geometry.frag", "frag"}, {"fullscreen.vert", "vert"},
    {"deferred_lighting.frag", "frag"}, {"forward.frag", "frag"},
    {"transparent.frag", "frag"}, {"outline.frag", "frag"}, {"gbuffer_decode.frag", "frag"},
    {"tonemap.frag", "frag"}, {"debug_view.frag", "frag"},
    {"light_volume.vert", "vert"}, {"light_volume.frag", "frag"}, {"saturate_radiance.comp", "comp"},
};

TEST(ShaderVariants, RepresentativeVariantsCompileWithGlslangValidator) {
    skipUnlessEgl();
    const std::string validator = GBR_GLSLANG_VALIDATOR;
    if (validator.empty() || validator.find("NOTFOUND") != std::string::npos)
        GTEST_SKIP() << "glslangValidator not installed (package glslang-tools)";
    const auto dir = std::filesystem::temp_directory_path() / ("gbr-glsl-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    // Variants go to glslangValidator in batches (it compiles each file on its own and names
    // the failing file), ~100x faster than one process per variant; batches keep each
    // command line under the kernel's 128 KiB limit for one argument (sh -c "...").
    std::vector<std::string> files;
    std::map<std::string, std::string> described;
    int index = 0;
    for (const ShaderFeatures& features : representativeShaderFeatures()) {
        for (const Stage& stage : kStages) {
            auto source = gl::assembleShader(stage.file, features.preludeDefines());
            ASSERT_TRUE(source) << source.error().message;
            const std::string name = "v" + std::to_string(index++) + "." + stage.glslang_stage;
            std::ofstream(dir / name) << *source;
            described[name] = std::string(stage.file) + " [" + features.describe() + "]";
            files.push_back((dir / name).string());
        }
    }
    std::string output;
    int status = 0;
    constexpr std::size_t kBatch = 512;
    for (std::size_t first = 0; first < files.size(); first += kBatch) {
        std::string command = validator;
        for (std::size_t f = first; f < std::min(files.size(), first + kBatch); ++f) command += " " + files[f];
        FILE* pipe = popen((command + " 2>&1").c_str(), "r");
        ASSERT_NE(pipe, nullptr);
        char buffer[512];
        while (std::fgets(buffer, sizeof buffer, pipe)) output += buffer;
        status |= pclose(pipe);
    }
    std::string failing;
    for (const auto& [name, what] : described)
        if (output.find(name + "\nERROR") != std::string::npos || output.find("ERROR: " + (dir / name).string()) != std::string::npos)
            failing += "  " + what + "\n";
    EXPECT_EQ(status, 0) << failing << output.substr(0, 4000);
    EXPECT_EQ(index, int(representativeShaderFeatures().size() * std::size(kStages)));
    std::filesystem::remove_all(dir);
}

TEST(ShaderVariants, BindingsGlslAgreesWithBindingsH) {
    skipUnlessEgl();
    auto text = findResource("shaders/common/bindings.glsl");
    ASSERT_TRUE(text);
    std::map<std::string, unsigned> glsl;
    std::istringstream lines{std::string(*text)};
    std::string line;
    const std::regex define(R"(#define\s+(\w+)\s+(\d+))");
    std::smatch m;
    while (std::getline(lines, line))
        if (std::regex_search(line, m, define)) glsl[m[1]] = unsigned(std::stoul(m[2]));
    const std::map<std::string, unsigned> cpp = {
        {"GBR_BINDING_FRAME", binding::kFrame},
        {"GBR_BINDING_COUNTERS", binding::kCounters},
        {"GBR_BINDING_VOLUME_VERTICES", binding::kVolumeVertices},
        {"GBR_BINDING_VOLUME_INSTANCES", binding::kVolumeInstances},
        {"GBR_UNIT_BASE_TEXTURE", binding::kUnitBaseTexture},
        {"GBR_UNIT_EMISSIVE_TEXTURE", binding::kUnitEmissiveTexture},
        {"GBR_UNIT_NORMAL_TEXTURE", binding::kUnitNormalTexture},
        {"GBR_UNIT_METALLIC_ROUGHNESS_TEXTURE", binding::kUnitMetallicRoughnessTexture},
        {"GBR_UNIT_LIGHT_TABLE", binding::kUnitLightTable},
        {"GBR_UNIT_LIGHT_REACH_TABLE", binding::kUnitLightReachTable},
        {"GBR_UNIT_MATERIAL_TABLE", binding::kUnitMaterialTable},
        {"GBR_UNIT_LIGHT_CELLS", binding::kUnitLightCells},
        {"GBR_UNIT_LIGHT_INDICES", binding::kUnitLightIndices},
    };
    EXPECT_EQ(glsl, cpp);
}

// The G-buffer's texture units come from its layout; they must not collide with the
// material textures' units, which the geometry pass binds while... and the lighting pass
// never unbinds.
TEST(ShaderVariants, GBufferUnitsDoNotCollideWithMaterialTextureUnits) {
    skipUnlessEgl();
    const unsigned material_units[] = {binding::kUnitBaseTexture, binding::kUnitEmissiveTexture,
                                       binding::kUnitNormalTexture, binding::kUnitMetallicRoughnessTexture};
    for (GBufferLayoutKind kind : gbufferLayoutKinds())
        for (const GBufferAttachment& a : gbufferLayout(kind).attachments)
            for (unsigned u : material_units) {
                EXPECT_NE(a.unit, int(u)) << gbufferLayoutName(kind) << " " << a.name;
            }
}

TEST(ShaderVariants, AssemblerReportsAMissingInclude) {
    skipUnlessEgl();
    auto missing = gl::assembleShader("no-such-shader.frag", {});
    ASSERT_FALSE(missing);
    EXPECT_NE(missing.error().message.find("no-such-shader.frag"), std::string::npos);
}

}  // namespace
}  // namespace gbr::test
