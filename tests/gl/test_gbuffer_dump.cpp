// gbr dump (SPEC 7): the channels, their types in the file, and what they hold, checked
// against quantities computed here from the scene alone (the camera definition of SPEC 2 and
// a brute-force double-precision ray cast over the scene's triangles), not from the
// renderer's code.
//
// Tolerances, and why:
// - Sum of terms: the shader adds four non-negative float vectors, so the float sum differs
//   from the exact sum of the stored terms by at most 3 roundings, 3 * 2^-24 ~ 1.8e-7
//   relative; 1e-6 leaves a 5x margin. The absolute floor 1e-30 only covers GPUs that flush
//   float denormals (< 1.2e-38) to zero, which GLSL allows.
// - |N| = 1: N is normalised in double and rounded to float: each component is off by at
//   most 2^-24 relative, so |N| by ~1e-7; 1e-6 is a 10x margin.
// - P on the pixel's ray: rasterisers snap vertices to a 1/256-pixel grid (8 subpixel bits,
//   both llvmpipe and desktop GPUs), so the interpolated position is that of a point within
//   1/512 pixel of the pixel centre; float view-space positions add ~1e-6 relative, i.e.
//   ~1e-4 pixel here. P must project to within 0.01 pixel of the pixel centre.
// - Z = dot(P - eye, forward): both come from the same float view-space position, P through
//   a double transform then a float rounding of each world coordinate (2^-24 |P|), Z by one
//   float rounding; 1e-6 (|P| + |eye|) bounds the difference with a 4x margin.
// - Z against the CPU ray cast: the 1/512-pixel snapping moves the sampled point along the
//   surface; at the most grazing surface of the test scene (the floor's far edge, ~80 degrees
//   incidence, 1.6e-2 rad per pixel) that changes Z by < 2e-4 relative; the bound is 2e-3.
// - N against the face normal on flat faces: every vertex of a face carries the same unit
//   normal, so interpolation and float normalisation leave ~1e-7; the bound is 1e-5.
#include "support/gl_test_support.h"

#include "image/image.h"
#include "render/gbuffer_dump.h"
#include "frame/view.h"
#include "scene/scene_loader.h"

#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfInputFile.h>
#include <OpenEXR/ImfMatrixAttribute.h>
#include <OpenEXR/ImfStringAttribute.h>
#include <glm/gtc/matrix_transform.hpp>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <set>

namespace gbr::test {
namespace {

namespace fs = std::filesystem;

constexpr int kWidth = 128;
constexpr int kHeight = 72;

// Every channel of SPEC 7, the order of the table.
const std::vector<std::string>& specChannels() {
    static const std::vector<std::string> kNames = {
        "R", "G", "B", "A", "albedo.R", "albedo.G", "albedo.B", "N.X", "N.Y", "N.Z",
        "P.X", "P.Y", "P.Z", "Z", "ambient.R", "ambient.G", "ambient.B", "diffuse.R",
        "diffuse.G", "diffuse.B", "specular.R", "specular.G", "specular.B", "emission.R",
        "emission.G", "emission.B", "material.X", "object.X", "primitive.X", "lights.X"};
    return kNames;
}

// A floor, a rotated cube and a sphere with three materials, lit by one light of each type,
// plus two lights that culling must drop (one zero, one whose cutoff reach ends far behind the
// camera), an ambient term and a coloured background above the floor's far edge.
Scene dumpScene() {
    Scene s = emptyScene(kWidth, kHeight);
    s.image.background = glm::dvec3(0.1, 0.2, 0.3);
    s.ambient = glm::dvec3(0.2, 0.25, 0.3);
    Material floor_m{.name = "floor", .color = {0.7, 0.6, 0.5}, .k_specular = 0.2, .shininess = 8.0};
    Material box_m{.name = "box", .color = {0.2, 0.5, 0.9}, .emission = {0.05, 0.1, 0.0}};
    Material ball_m{.name = "ball", .color = {0.9, 0.3, 0.2}, .k_ambient = 0.1, .k_diffuse = 0.5,
                    .k_specular = 0.4, .shininess = 40.0};
    const int floor_mat = addMaterial(s, floor_m);
    const int box_mat = addMaterial(s, box_m);
    const int ball_mat = addMaterial(s, ball_m);
    addInstance(s, addMesh(s, PrimitiveKind::Plane, 2), glm::scale(glm::dmat4(1.0), glm::dvec3(6, 1, 6)),
                floor_mat);
    glm::dmat4 box = glm::translate(glm::dmat4(1.0), glm::dvec3(-1.0, 0.5, 0.0));
    box = glm::rotate(box, glm::radians(30.0), glm::dvec3(0, 1, 0));
    addInstance(s, addMesh(s, PrimitiveKind::Cube), box, box_mat);
    glm::dmat4 ball = glm::translate(glm::dmat4(1.0), glm::dvec3(1.0, 0.6, 0.3));
    ball = glm::scale(ball, glm::dvec3(1.2));
    addInstance(s, addMesh(s, PrimitiveKind::Sphere, 16), ball, ball_mat);
    lookAt(s, {0.0, 1.5, 5.0}, {0.0, 0.5, 0.0});

    Light sun{.type = LightType::Directional, .direction = glm::normalize(glm::dvec3(0.4, -1.0, -0.3)),
              .intensity = {0.8, 0.8, 0.7}};
    Light lamp{.type = LightType::Point, .position = {0.5, 2.0, 1.5}, .intensity = {1.5, 1.2, 1.0}};
    Light spot{.type = LightType::Spot, .position = {-1.5, 3.0, 1.0},
               .direction = glm::normalize(glm::dvec3(0.3, -1.0, -0.2)), .intensity = {0.6, 0.9, 1.2},
               .attenuation = {1.0, 0.0, 0.0}, .cutoff_deg = 35.0, .exponent = 4.0};
    Light off{.type = LightType::Point, .position = {0.0, 1.0, 0.0}, .intensity = {0.0, 0.0, 0.0}};
    // Reach at the default cutoff 1e-3: sqrt(1 / 1e-3) ~ 32 m, all of it behind the camera.
    Light behind{.type = LightType::Point, .position = {0.0, 1.0, 100.0}, .intensity = {1.0, 1.0, 1.0}};
    s.lights = {sun, lamp, spot, off, behind};
    return s;
}

struct DumpRender {
    Scene scene;
    FrameResult frame;
    ViewSetup view;
    ChannelImage image;
};

DumpRender renderDump(Scene scene, const std::vector<std::string>& layers = {}) {
    DumpRender r;
    r.scene = std::move(scene);
    r.frame = renderOrFail(r.scene, {.strategy = LightingStrategy::DeferredNaive, .dump = true});
    r.view = makeViewSetup(r.scene.camera, r.scene.image.width, r.scene.image.height);
    auto built = buildGBufferDump(r.frame, r.view, layers);
    if (!built) ADD_FAILURE() << built.error().message;
    else r.image = std::move(*built);
    return r;
}

// The dump of dumpScene(), rendered once for the whole executable.
const DumpRender& sceneDump() {
    static const DumpRender kDump = renderDump(dumpScene());
    return kDump;
}

const std::vector<float>& channel(const ChannelImage& image, const std::string& name) {
    const ImageChannel* c = image.find(name);
    if (!c) {
        ADD_FAILURE() << "no channel " << name;
        static const std::vector<float> kEmpty(std::size_t(kWidth) * kHeight, 0.0f);
        return kEmpty;
    }
    return c->values;
}

glm::dvec3 vec3At(const ChannelImage& image, const std::string& layer, const char* comps, std::size_t i) {
    glm::dvec3 v;
    for (int c = 0; c < 3; ++c) v[c] = channel(image, layer + "." + comps[c])[i];
    return v;
}

// The nearest triangle along a ray, found by testing every triangle of every instance in
// double precision (Moller-Trumbore). No BVH, no code shared with the renderers.
struct CpuHit {
    bool hit = false;
    double t = std::numeric_limits<double>::infinity();
    int object = -1;
    int primitive = -1;
    int material = -1;
    int instance = -1;
    double min_barycentric = 0.0;
    glm::dvec3 face_normal{0.0};
};

CpuHit castRay(const Scene& s, const Ray& ray) {
    CpuHit best;
    for (std::size_t k = 0; k < s.instances.size(); ++k) {
        const Instance& inst = s.instances[k];
        const Mesh& mesh = s.meshes[std::size_t(inst.mesh)];
        for (std::size_t tri = 0; tri < mesh.triangle_count(); ++tri) {
            glm::dvec3 v[3];
            for (int c = 0; c < 3; ++c)
                v[c] = glm::dvec3(inst.transform *
                                  glm::dvec4(glm::dvec3(mesh.vertices[mesh.indices[3 * tri + c]].position), 1.0));
            const glm::dvec3 e1 = v[1] - v[0], e2 = v[2] - v[0];
            const glm::dvec3 p = glm::cross(ray.direction, e2);
            const double det = glm::dot(e1, p);
            if (std::abs(det) < 1e-14) continue;
            const glm::dvec3 to = ray.origin - v[0];
            const double u = glm::dot(to, p) / det;
            const glm::dvec3 q = glm::cross(to, e1);
            const double w = glm::dot(ray.direction, q) / det;
            const double t = glm::dot(e2, q) / det;
            if (u < 0.0 || w < 0.0 || u + w > 1.0 || t <= 0.0 || t >= best.t) continue;
            best.hit = true;
            best.t = t;
            best.object = inst.object;
            best.primitive = int(tri);
            best.material = std::max(inst.material(s.meshes), 0);
            best.instance = int(k);
            best.min_barycentric = std::min({u, w, 1.0 - u - w});
            best.face_normal = glm::normalize(glm::cross(e1, e2));
        }
    }
    return best;
}

// Where world point p lands in the image, in pixels (x right, y down), from SPEC 2's camera.
glm::dvec2 projectToPixels(const Scene& s, glm::dvec3 p) {
    const Camera& c = s.camera;
    const glm::dvec3 right = glm::normalize(glm::cross(c.forward, c.up));
    const glm::dvec3 up = glm::cross(right, c.forward);
    const glm::dvec3 d = p - c.position;
    const double depth = glm::dot(d, c.forward);
    const double t = std::tan(glm::radians(c.fov_y_deg) * 0.5);
    const double aspect = double(s.image.width) / s.image.height;
    const double ndc_x = glm::dot(d, right) / depth / (t * aspect);
    const double ndc_y = glm::dot(d, up) / depth / t;
    return {(ndc_x + 1.0) * 0.5 * s.image.width, (1.0 - ndc_y) * 0.5 * s.image.height};
}

bool isSurface(const ChannelImage& image, std::size_t i) { return channel(image, "A")[i] == 1.0f; }

// A temporary folder removed at the end of the test.
struct TempDir {
    fs::path path;
    TempDir() {
        path = fs::temp_directory_path() /
               ("gbr-dump-test-" + std::to_string(::getpid()) + "-" +
                ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::create_directories(path);
    }
    ~TempDir() {
        std::error_code ignored;
        fs::remove_all(path, ignored);
    }
};

struct CommandResult {
    int exit_code = -1;
    std::string output;  // stdout and stderr together
};

// Runs the gbr binary under test with the backend of this test run (or `backend`), after
// the environment assignments `environment` ("NAME=value ...").
CommandResult runGbr(const std::string& arguments, const std::string& backend = backendUnderTestName(),
                     const std::string& environment = "") {
    const std::string command = (environment.empty() ? "" : "env " + environment + " ") + "'" +
                                GBR_BINARY + "' " + arguments + " --backend " + backend + " 2>&1";
    CommandResult r;
    FILE* pipe = popen(command.c_str(), "r");
    if (!pipe) return r;
    char buffer[4096];
    while (std::size_t n = std::fread(buffer, 1, sizeof buffer, pipe)) r.output.append(buffer, n);
    const int status = pclose(pipe);
    r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return r;
}

std::map<std::string, Imf::PixelType> channelTypesInFile(const fs::path& path) {
    std::map<std::string, Imf::PixelType> out;
    Imf::InputFile file(path.c_str());
    for (auto it = file.header().channels().begin(); it != file.header().channels().end(); ++it)
        out[it.name()] = it.channel().type;
    return out;
}

TEST(GBufferDump, HasEveryChannelOfTheSpecInMemory) {
    const DumpRender& d = sceneDump();
    std::vector<std::string> names;
    for (const ImageChannel& c : d.image.channels) names.push_back(c.name);
    EXPECT_EQ(names, specChannels());
    EXPECT_EQ(d.image.width, kWidth);
    EXPECT_EQ(d.image.height, kHeight);
    for (const ImageChannel& c : d.image.channels)
        EXPECT_EQ(c.values.size(), std::size_t(kWidth) * kHeight) << c.name;
}

TEST(GBufferDump, FileHoldsEveryChannelAsFloatAndReadsBackExactly) {
    const DumpRender& d = sceneDump();
    TempDir dir;
    const fs::path file = dir.path / "dump.exr";
    auto report = writeExrChannels(file, d.image, false);
    ASSERT_TRUE(report) << report.error().message;
    EXPECT_TRUE(report->clean()) << "a float dump of an LDR scene changes nothing";

    const auto types = channelTypesInFile(file);
    EXPECT_EQ(types.size(), specChannels().size());
    for (const std::string& name : specChannels()) {
        ASSERT_TRUE(types.count(name)) << "file lacks " << name;
        EXPECT_EQ(types.at(name), Imf::FLOAT) << name;
    }
    {
        Imf::InputFile in(file.c_str());
        EXPECT_TRUE(in.isComplete());
        EXPECT_EQ(in.header().dataWindow().max.x - in.header().dataWindow().min.x + 1, kWidth);
        EXPECT_EQ(in.header().dataWindow().max.y - in.header().dataWindow().min.y + 1, kHeight);
        for (const char* m : {"worldToCamera", "worldToNDC", "gbr.projection"})
            EXPECT_NE(in.header().findTypedAttribute<Imf::M44fAttribute>(m), nullptr) << m;
    }

    // Through the OpenEXR API (readExrChannels): every value as written, bit for bit (+Inf of
    // the Z background included), rows in the same order.
    auto back = readExrChannels(file);
    ASSERT_TRUE(back) << back.error().message;
    ASSERT_EQ(back->width, kWidth);
    ASSERT_EQ(back->height, kHeight);
    for (const ImageChannel& c : d.image.channels) {
        const ImageChannel* r = back->find(c.name);
        ASSERT_NE(r, nullptr) << c.name;
        ASSERT_EQ(r->values.size(), c.values.size());
        std::size_t differ = 0;
        for (std::size_t i = 0; i < c.values.size(); ++i)
            if (std::memcmp(&r->values[i], &c.values[i], sizeof(float)) != 0) ++differ;
        EXPECT_EQ(differ, 0u) << c.name;
    }
    for (const auto& [key, m] : d.image.matrix_attributes) {
        ASSERT_TRUE(back->matrix_attributes.count(key)) << key;
        EXPECT_EQ(back->matrix_attributes.at(key), m) << key;
    }
}

TEST(GBufferDump, HalfFileKeepsFloatOnlyWhereHalfCannotHoldTheValues) {
    const DumpRender& d = sceneDump();
    TempDir dir;
    const fs::path file = dir.path / "half.exr";
    auto report = writeExrChannels(file, d.image, true);
    ASSERT_TRUE(report) << report.error().message;
    EXPECT_TRUE(report->clean()) << "nothing in this scene exceeds the half range";
    const auto types = channelTypesInFile(file);
    EXPECT_EQ(types.size(), specChannels().size());
    const std::set<std::string> kept_float = {"Z", "P.X", "P.Y", "P.Z", "material.X", "object.X", "primitive.X", "lights.X"};
    for (const std::string& name : specChannels()) {
        ASSERT_TRUE(types.count(name)) << "file lacks " << name;
        EXPECT_EQ(keepsFloatInHalfMode(name), kept_float.count(name) == 1) << name;
        EXPECT_EQ(types.at(name), kept_float.count(name) ? Imf::FLOAT : Imf::HALF) << name;
    }
    // The float channels stay exact; the half ones are the values rounded to half (11-bit
    // significand: 2^-11 relative), and finite.
    auto back = readExrChannels(file);
    ASSERT_TRUE(back) << back.error().message;
    for (const ImageChannel& c : d.image.channels) {
        const ImageChannel* r = back->find(c.name);
        ASSERT_NE(r, nullptr) << c.name;
        for (std::size_t i = 0; i < c.values.size(); ++i) {
            if (kept_float.count(c.name)) {
                ASSERT_EQ(std::memcmp(&r->values[i], &c.values[i], sizeof(float)), 0) << c.name << " " << i;
            } else {
                ASSERT_TRUE(std::isfinite(r->values[i])) << c.name;
                ASSERT_NEAR(r->values[i], c.values[i], std::abs(c.values[i]) * std::ldexp(1.0, -11) + 6e-8)
                    << c.name << " " << i;
            }
        }
    }
}

TEST(GBufferDump, TermsSumToTheBeautyOnOpaquePixels) {
    const DumpRender& d = sceneDump();
    const char* rgb[3] = {"R", "G", "B"};
    const char* comps = "RGB";
    int checked = 0;
    glm::dvec3 seen_terms[4]{};
    for (std::size_t i = 0; i < std::size_t(kWidth) * kHeight; ++i) {
        if (!isSurface(d.image, i)) continue;
        const glm::dvec3 a = vec3At(d.image, "ambient", comps, i), df = vec3At(d.image, "diffuse", comps, i),
                         sp = vec3At(d.image, "specular", comps, i), em = vec3At(d.image, "emission", comps, i);
        seen_terms[0] = glm::max(seen_terms[0], a);
        seen_terms[1] = glm::max(seen_terms[1], df);
        seen_terms[2] = glm::max(seen_terms[2], sp);
        seen_terms[3] = glm::max(seen_terms[3], em);
        for (int c = 0; c < 3; ++c) {
            const double sum = a[c] + df[c] + sp[c] + em[c];
            const double beauty = channel(d.image, rgb[c])[i];
            ASSERT_NEAR(beauty, sum, 1e-6 * sum + 1e-30) << "pixel " << i % kWidth << "," << i / kWidth << " " << rgb[c];
        }
        ++checked;
    }
    EXPECT_GT(checked, kWidth * kHeight / 4);
    // The scene is built so that every term is nonzero somewhere; a term channel stuck at 0
    // would pass the sum check only if another channel carried it.
    for (int t = 0; t < 4; ++t) EXPECT_GT(seen_terms[t].r + seen_terms[t].g + seen_terms[t].b, 0.01) << "term " << t;
}

// SPEC 7: R G B A is the final image, transparent surfaces included; everything else
// describes the opaque surface behind them. A half-transparent quad in front of the scene
// must change R G B where it covers the view and nothing else, anywhere.
TEST(GBufferDump, TransparentSurfacesChangeOnlyTheBeauty) {
    Scene s = dumpScene();
    Material glass{.name = "glass", .color = {1.0, 1.0, 1.0}, .emission = {5.0, 0.0, 0.0}, .opacity = 0.5,
                   .double_sided = true};
    const int glass_mat = addMaterial(s, glass);
    glm::dmat4 quad = glm::translate(glm::dmat4(1.0), glm::dvec3(-0.3, 0.8, 2.0));
    quad = glm::rotate(quad, glm::radians(90.0), glm::dvec3(1, 0, 0));  // normal +y -> +z
    addInstance(s, addMesh(s, PrimitiveKind::Plane, 1), glm::scale(quad, glm::dvec3(1.6)), glass_mat);
    const int quad_instance = int(s.instances.size()) - 1;
    const DumpRender with = renderDump(s);
    const DumpRender& without = sceneDump();
    ASSERT_TRUE(with.frame.plan.runs("transparency")) << with.frame.plan.explain();

    Scene quad_only = s;
    quad_only.instances = {s.instances[std::size_t(quad_instance)]};
    int covered = 0, uncovered = 0;
    for (int j = 0; j < kHeight; ++j)
        for (int i = 0; i < kWidth; ++i) {
            const std::size_t k = std::size_t(j) * kWidth + i;
            for (const ImageChannel& c : without.image.channels) {
                if (c.name.size() == 1 && c.name != "Z") continue;  // R G B A may change
                const float a = c.values[k], b = channel(with.image, c.name)[k];
                ASSERT_EQ(std::memcmp(&a, &b, sizeof a), 0) << c.name << " at " << i << "," << j;
            }
            const CpuHit glass_hit = castRay(quad_only, pixelRay(s, i, j));
            if (!isSurface(without.image, k)) continue;
            if (glass_hit.hit && glass_hit.min_barycentric > 0.02) {
                // Over compositing: R = 0.5 R_glass + 0.5 R_behind with R_glass >= its emission
                // 5 and R_behind (= the sum of the terms) < 3 in this scene: R - sum > 1.
                const double sum = channel(with.image, "ambient.R")[k] + channel(with.image, "diffuse.R")[k] +
                                   channel(with.image, "specular.R")[k] + channel(with.image, "emission.R")[k];
                const double beauty = channel(with.image, "R")[k];
                ASSERT_LT(sum, 3.0) << "pixel " << i << "," << j;
                ASSERT_GT(beauty - sum, 1.0) << "pixel " << i << "," << j << " is behind the glass";
                ++covered;
            } else if (!glass_hit.hit) {
                for (const char* c : {"R", "G", "B"})
                    ASSERT_EQ(channel(with.image, c)[k], channel(without.image, c)[k]) << c << " at " << i << "," << j;
                ++uncovered;
            }
        }
    // The quad covers ~4% of this 128x72 frame (384 pixels measured); 1/30 of the frame
    // still proves the comparison below is made over a real area.
    EXPECT_GT(covered, kWidth * kHeight / 30);
    EXPECT_GT(uncovered, kWidth * kHeight / 4);
}

TEST(GBufferDump, NormalsAreUnitAndMatchFlatFaces) {
    const DumpRender& d = sceneDump();
    int unit_checked = 0, flat_checked = 0;
    for (int j = 0; j < kHeight; ++j)
        for (int i = 0; i < kWidth; ++i) {
            const std::size_t k = std::size_t(j) * kWidth + i;
            if (!isSurface(d.image, k)) continue;
            const glm::dvec3 n = vec3At(d.image, "N", "XYZ", k);
            ASSERT_NEAR(glm::length(n), 1.0, 1e-6) << "pixel " << i << "," << j;
            ++unit_checked;
            const CpuHit hit = castRay(d.scene, pixelRay(d.scene, i, j));
            // The floor (instance 0) and the cube (instance 1) are flat per face.
            if (!hit.hit || hit.instance > 1 || hit.min_barycentric < 0.02) continue;
            for (int c = 0; c < 3; ++c)
                ASSERT_NEAR(n[c], hit.face_normal[c], 1e-5) << "pixel " << i << "," << j;
            ++flat_checked;
        }
    EXPECT_GT(unit_checked, kWidth * kHeight / 3);
    EXPECT_GT(flat_checked, kWidth * kHeight / 4);
}

TEST(GBufferDump, PositionsLieOnThePixelRayAtTheDepthOfZ) {
    const DumpRender& d = sceneDump();
    const glm::dvec3 eye = d.scene.camera.position;
    const glm::dvec3 forward = glm::normalize(d.scene.camera.forward);
    int checked = 0;
    double worst_px = 0.0;
    for (int j = 0; j < kHeight; ++j)
        for (int i = 0; i < kWidth; ++i) {
            const std::size_t k = std::size_t(j) * kWidth + i;
            if (!isSurface(d.image, k)) continue;
            const glm::dvec3 p = vec3At(d.image, "P", "XYZ", k);
            const double z = channel(d.image, "Z")[k];
            ASSERT_GT(z, 0.0);
            ASSERT_NEAR(z, glm::dot(p - eye, forward), 1e-6 * (glm::length(p) + glm::length(eye)))
                << "pixel " << i << "," << j;
            const glm::dvec2 at = projectToPixels(d.scene, p);
            const double off = glm::length(at - glm::dvec2(i + 0.5, j + 0.5));
            worst_px = std::max(worst_px, off);
            ASSERT_LT(off, 0.01) << "pixel " << i << "," << j << ": P projects to " << at.x << "," << at.y;
            // The ray through this pixel centre, cast on the CPU, meets the same surface at
            // the same depth (away from triangle edges, where rasterisation may pick either).
            const Ray ray = pixelRay(d.scene, i, j);
            const CpuHit hit = castRay(d.scene, ray);
            ASSERT_TRUE(hit.hit) << "pixel " << i << "," << j << " is covered but its ray meets nothing";
            if (hit.min_barycentric < 0.02) continue;
            const double want_z = hit.t * glm::dot(ray.direction, forward);
            ASSERT_NEAR(z, want_z, 2e-3 * want_z) << "pixel " << i << "," << j;
            ++checked;
        }
    EXPECT_GT(checked, kWidth * kHeight / 4);
    RecordProperty("worst_projection_error_px", std::to_string(worst_px));
}

TEST(GBufferDump, IdsNameTheSurfaceTheRayMeets) {
    const DumpRender& d = sceneDump();
    const auto& material = channel(d.image, "material.X");
    const auto& object = channel(d.image, "object.X");
    const auto& primitive = channel(d.image, "primitive.X");
    int checked = 0;
    std::set<int> objects_seen;
    for (int j = 0; j < kHeight; ++j)
        for (int i = 0; i < kWidth; ++i) {
            const std::size_t k = std::size_t(j) * kWidth + i;
            const CpuHit hit = castRay(d.scene, pixelRay(d.scene, i, j));
            if (!isSurface(d.image, k) || !hit.hit || hit.min_barycentric < 0.02) continue;
            ASSERT_EQ(object[k], float(hit.object)) << "pixel " << i << "," << j;
            ASSERT_EQ(primitive[k], float(hit.primitive)) << "pixel " << i << "," << j;
            ASSERT_EQ(material[k], float(hit.material)) << "pixel " << i << "," << j;
            objects_seen.insert(hit.object);
            ++checked;
        }
    EXPECT_EQ(objects_seen.size(), 3u) << "floor, cube and sphere are all visible";
    EXPECT_GT(checked, kWidth * kHeight / 4);
}

TEST(GBufferDump, BackgroundHasInfiniteDepthAndNoIds) {
    const DumpRender& d = sceneDump();
    int background = 0;
    for (int j = 0; j < kHeight; ++j)
        for (int i = 0; i < kWidth; ++i) {
            const std::size_t k = std::size_t(j) * kWidth + i;
            const CpuHit hit = castRay(d.scene, pixelRay(d.scene, i, j));
            if (isSurface(d.image, k)) continue;
            if (hit.hit && hit.min_barycentric > 0.02)
                ADD_FAILURE() << "pixel " << i << "," << j << " is background but its ray meets object " << hit.object;
            ++background;
            const float z = channel(d.image, "Z")[k];
            ASSERT_TRUE(std::isinf(z) && z > 0) << "pixel " << i << "," << j << " Z = " << z;
            for (const char* id : {"material.X", "object.X", "primitive.X"})
                ASSERT_EQ(channel(d.image, id)[k], -1.0f) << id << " at " << i << "," << j;
            ASSERT_EQ(channel(d.image, "lights.X")[k], 0.0f) << "background is never lit";
            ASSERT_EQ(channel(d.image, "A")[k], 0.0f);
            for (int c = 0; c < 3; ++c)
                ASSERT_FLOAT_EQ(channel(d.image, std::string(1, "RGB"[c]))[k], float(d.scene.image.background[c]));
        }
    EXPECT_GT(background, kWidth * kHeight / 20) << "the scene shows sky above the floor";
}

TEST(GBufferDump, LightsChannelCountsTheLightsKeptByCulling) {
    const DumpRender& d = sceneDump();
    const std::size_t kept = d.frame.plan.lights.lights.size();
    ASSERT_EQ(kept, 3u) << "the zero light and the light behind the camera are culled";
    ASSERT_EQ(d.frame.plan.lights.total, d.scene.lights.size());
    ASSERT_EQ(d.frame.plan.strategy, LightingStrategy::DeferredNaive);
    const auto& lights = channel(d.image, "lights.X");
    for (std::size_t k = 0; k < lights.size(); ++k)
        ASSERT_EQ(lights[k], isSurface(d.image, k) ? float(kept) : 0.0f) << "pixel " << k;
}

TEST(GBufferDump, AlbedoIsTheMaterialColour) {
    const DumpRender& d = sceneDump();
    const auto& material = channel(d.image, "material.X");
    for (std::size_t k = 0; k < material.size(); ++k) {
        if (!isSurface(d.image, k)) {
            ASSERT_EQ(vec3At(d.image, "albedo", "RGB", k), glm::dvec3(0.0));
            continue;
        }
        const glm::dvec3 want = d.scene.materials[std::size_t(material[k])].color;
        const glm::dvec3 got = vec3At(d.image, "albedo", "RGB", k);
        for (int c = 0; c < 3; ++c) ASSERT_NEAR(got[c], want[c], 1e-7) << "pixel " << k;
    }
}

TEST(GBufferDump, LayersRestrictTheChannels) {
    const DumpRender d = renderDump(dumpScene(), {"Z", "albedo", "lights"});
    std::set<std::string> names;
    for (const ImageChannel& c : d.image.channels) names.insert(c.name);
    EXPECT_EQ(names, (std::set<std::string>{"albedo.R", "albedo.G", "albedo.B", "Z", "lights.X"}));
    // The values are those of the full dump.
    for (const ImageChannel& c : d.image.channels)
        EXPECT_EQ(std::memcmp(c.values.data(), channel(sceneDump().image, c.name).data(), c.values.size() * sizeof(float)), 0)
            << c.name;
    auto unknown = buildGBufferDump(d.frame, d.view, {"N", "normals"});
    ASSERT_FALSE(unknown);
    EXPECT_EQ(unknown.error().code, ExitCode::BadInput);
    EXPECT_NE(unknown.error().message.find("normals"), std::string::npos) << unknown.error().message;
}

// The attributes named after OpenEXR's standard ones must mean what ImfStandardAttributes.h
// says: worldToCamera maps to a left-handed camera space looking down +z (RenderMan's), and
// worldToNDC to (0,0) top-left, (1,1) bottom-right after the divide. Imath multiplies row
// vectors: p' = p * M.
TEST(GBufferDump, CameraAttributesFollowOpenExrConventions) {
    const DumpRender& d = sceneDump();
    const auto& w2c = d.image.matrix_attributes.at("worldToCamera");
    const auto& w2ndc = d.image.matrix_attributes.at("worldToNDC");
    Imath::M44f to_camera, to_ndc;
    std::memcpy(&to_camera.x[0][0], w2c.data(), sizeof to_camera.x);
    std::memcpy(&to_ndc.x[0][0], w2ndc.data(), sizeof to_ndc.x);
    // A point 3 m in front of the camera, up and to the right of the view axis.
    const Camera& c = d.scene.camera;
    const glm::dvec3 right = glm::normalize(glm::cross(c.forward, c.up));
    const glm::dvec3 up = glm::cross(right, c.forward);
    const glm::dvec3 p = c.position + 3.0 * c.forward + 0.5 * right + 0.25 * up;
    Imath::V3f camera_p;
    to_camera.multVecMatrix(Imath::V3f(float(p.x), float(p.y), float(p.z)), camera_p);
    const glm::dvec2 px = projectToPixels(d.scene, p);
    Imath::V3f ndc_p;
    to_ndc.multVecMatrix(Imath::V3f(float(p.x), float(p.y), float(p.z)), ndc_p);  // divides by w
    // RenderMan camera space (looks along +z) and NDC with (0,0) at the top-left, to float.
    EXPECT_NEAR(camera_p.x, 0.5, 1e-5);
    EXPECT_NEAR(camera_p.y, 0.25, 1e-5);
    EXPECT_NEAR(camera_p.z, 3.0, 1e-5);
    EXPECT_NEAR(ndc_p.x, px.x / kWidth, 1e-5);
    EXPECT_NEAR(ndc_p.y, px.y / kHeight, 1e-5);
}

// The command line: the written file, --layers, and the refusals (exit 2, SPEC 1).
TEST(GBufferDumpCommand, WritesTheFileWithItsAttributes) {
    TempDir dir;
    const fs::path out = dir.path / "dump.exr";
    const CommandResult r = runGbr("dump --quiet --size 64x36 -o '" + out.string() + "'");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    auto back = readExrChannels(out);
    ASSERT_TRUE(back) << back.error().message;
    EXPECT_EQ(back->width, 64);
    EXPECT_EQ(back->height, 36);
    std::set<std::string> names;
    for (const ImageChannel& c : back->channels) names.insert(c.name);
    EXPECT_EQ(names, std::set<std::string>(specChannels().begin(), specChannels().end()));
    EXPECT_EQ(channelTypesInFile(out).at("albedo.R"), Imf::FLOAT);
    EXPECT_EQ(back->string_attributes["gbr.version"], GBR_VERSION);
    EXPECT_NE(back->string_attributes["gbr.scene"].find("showcase"), std::string::npos)
        << back->string_attributes["gbr.scene"];
    for (const char* m : {"worldToCamera", "worldToNDC", "gbr.projection"})
        EXPECT_TRUE(back->matrix_attributes.count(m)) << m;
}

TEST(GBufferDumpCommand, LayersOptionRestrictsTheFile) {
    TempDir dir;
    const fs::path out = dir.path / "layers.exr";
    const CommandResult r = runGbr("dump --quiet --size 64x36 --layers N,Z,object -o '" + out.string() + "'");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    auto back = readExrChannels(out);
    ASSERT_TRUE(back) << back.error().message;
    std::set<std::string> names;
    for (const ImageChannel& c : back->channels) names.insert(c.name);
    EXPECT_EQ(names, (std::set<std::string>{"N.X", "N.Y", "N.Z", "Z", "object.X"}));
}

TEST(GBufferDumpCommand, UnknownLayerIsBadUsage) {
    TempDir dir;
    const fs::path out = dir.path / "bad.exr";
    const CommandResult r = runGbr("dump --quiet --size 64x36 --layers albedo,normalz -o '" + out.string() + "'");
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find("normalz"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(out));
}

// Bad usage is exit 2 whatever the machine: --layers is checked before a GL context is made.
// With no EGL vendor library, every EGL backend fails (exit 3) once a context is asked for.
TEST(GBufferDumpCommand, UnknownLayerIsBadUsageWithoutAGlContextToo) {
    TempDir dir;
    const fs::path out = dir.path / "bad.exr";
    const CommandResult r = runGbr("dump --quiet --size 16x16 --layers normalz -o '" + out.string() + "'", "egl",
                                   "__EGL_VENDOR_LIBRARY_FILENAMES=/nonexistent.json");
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find("normalz"), std::string::npos) << r.output;
}

TEST(GBufferDumpCommand, ForwardLightingIsRefused) {
    TempDir dir;
    const fs::path out = dir.path / "forward.exr";
    const CommandResult r = runGbr("dump --quiet --size 64x36 --lighting forward -o '" + out.string() + "'");
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find("forward"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(out));
}

TEST(GBufferDumpCommand, NonExrOutputIsRefused) {
    TempDir dir;
    const CommandResult r = runGbr("dump --quiet --size 64x36 -o '" + (dir.path / "dump.png").string() + "'");
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find("dump.png"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace gbr::test
