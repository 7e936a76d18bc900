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
#include <span>
#include <sstream>
#include <vector>

namespace gbr::test {
namespace {

void skipUnlessEgl() {
    if (backendUnderTestName() == "osmesa") GTEST_SKIP() << "backend-independent: runs under egl only";
}

struct Stage {
    std::string file;  // under shaders/
    std::string glslang_stage;
};

// Every shader program stage gbr embeds (the top level of shaders/; common/ holds includes),
// its glslang stage from its extension: a new shader file is validated without a list to
// keep up to date.
std::vector<Stage> shaderStages() {
    std::vector<Stage> out;
    for (const auto& [path, text] : embeddedResources()) {
        const std::string p(path);
        if (p.rfind("shaders/", 0) != 0 || p.find('/', 8) != std::string::npos) continue;
        const std::string ext = p.substr(p.rfind('.') + 1);
        if (ext == "vert" || ext == "frag" || ext == "comp") out.push_back({p.substr(8), ext});
    }
    return out;
}

TEST(ShaderVariants, EveryEmbeddedShaderStageIsValidated) {
    const std::vector<Stage> stages = shaderStages();
    auto has = [&](const char* file) {
        return std::any_of(stages.begin(), stages.end(), [&](const Stage& s) { return s.file == file; });
    };
    EXPECT_GE(stages.size(), 14u);
    EXPECT_TRUE(has("geometry.vert"));
    EXPECT_TRUE(has("depth_only.frag"));
    EXPECT_TRUE(has("saturate_radiance.comp"));
    EXPECT_FALSE(has("common/shading.glsl")) << "includes are not stages";
}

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
    const std::vector<Stage> stages = shaderStages();
    for (const ShaderFeatures& features : representativeShaderFeatures()) {
        for (const Stage& stage : stages) {
            auto source = gl::assembleShader(stage.file, features.preludeDefines());
            ASSERT_TRUE(source) << source.error().message;
            const std::string name = "v" + std::to_string(index++) + "." + stage.glslang_stage;
            std::ofstream(dir / name) << *source;
            described[name] = stage.file + " [" + features.describe() + "]";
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
    EXPECT_EQ(index, int(representativeShaderFeatures().size() * stages.size()));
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
    std::map<std::string, unsigned> cpp;
    using Table = std::span<const binding::NamedBinding>;
    for (Table table : {Table(binding::kBufferBindings), Table(binding::kTextureUnits)})
        for (const binding::NamedBinding& b : table) EXPECT_TRUE(cpp.emplace(b.define, b.point).second) << b.define;
    EXPECT_EQ(glsl, cpp);
}

// Every texture unit of passes/bindings.h and of each G-buffer layout is bound by one name
// only: the material textures, the tables and the light lists stay bound across passes (no
// pass unbinds them), so a G-buffer attachment on one of their units would replace it.
TEST(ShaderVariants, NoTwoTextureBindingsShareAUnit) {
    skipUnlessEgl();
    for (GBufferLayoutKind kind : gbufferLayoutKinds()) {
        std::map<int, std::string> owner;
        for (const binding::NamedBinding& b : binding::kTextureUnits)
            EXPECT_TRUE(owner.emplace(int(b.point), b.define).second) << b.define << " on unit " << b.point;
        for (const GBufferAttachment& a : gbufferLayout(kind).attachments) {
            if (a.unit < 0) continue;
            const auto [it, inserted] = owner.emplace(a.unit, a.name);
            EXPECT_TRUE(inserted) << gbufferLayoutName(kind) << " " << a.name << " on unit " << a.unit << ", held by "
                                  << it->second;
        }
    }
}

// Every flag of GBR_SHADER_FEATURE_FLAGS is on somewhere in the representative set with all
// others off and off somewhere with all others on, and some shader tests it: the flags come
// from the one list, so a new flag is checked without being named here.
TEST(ShaderVariants, EveryFlagIsValidatedAloneAndWithAllOthersAndReadByAShader) {
    skipUnlessEgl();
    const auto set = representativeShaderFeatures();
    const std::size_t flags = std::size(kShaderFeatureFlags);
    std::ostringstream shaders;
    for (const auto& entry : std::filesystem::recursive_directory_iterator(std::filesystem::path(GBR_SOURCE_DIR) / "shaders"))
        if (entry.is_regular_file()) shaders << std::ifstream(entry.path()).rdbuf();
    const std::string sources = shaders.str();
    for (const ShaderFeatureFlag& flag : kShaderFeatureFlags) {
        bool alone = false, all_but = false;
        for (const ShaderFeatures& f : set) {
            const std::size_t on = f.defines().size();  // one define per flag that is on
            alone |= f.*flag.member && on == 1;
            all_but |= !(f.*flag.member) && on == flags - 1;
        }
        EXPECT_TRUE(alone) << flag.define;
        EXPECT_TRUE(all_but) << flag.define;
        EXPECT_TRUE(std::regex_search(sources, std::regex(std::string("(ifdef|defined\\()\\s*") + flag.define + "\\b")))
            << flag.define << " is tested by no shader";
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
