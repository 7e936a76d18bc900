// cubeFaceView against GL's own rule for which cube texel a direction reads (GL 4.5 core,
// section 8.13, table 8.19: the major axis picks the face, (s_c, t_c) / |m_a| the place on
// it): a face's draw must put every direction where sampling the cube map looks for it.
#include "frame/view.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace gbr {
namespace {

struct FaceCoords {
    int face;
    double sc, tc, ma;
};

// The table, written out independently of the view code.
FaceCoords glCubeFace(const glm::dvec3& r) {
    const glm::dvec3 a = glm::abs(r);
    if (a.x >= a.y && a.x >= a.z) return r.x > 0 ? FaceCoords{0, -r.z, -r.y, a.x} : FaceCoords{1, r.z, -r.y, a.x};
    if (a.y >= a.z) return r.y > 0 ? FaceCoords{2, r.x, r.z, a.y} : FaceCoords{3, r.x, -r.z, a.y};
    return r.z > 0 ? FaceCoords{4, r.x, -r.y, a.z} : FaceCoords{5, -r.x, -r.y, a.z};
}

TEST(CubeFaceView, EveryDirectionLandsWhereGlSamplesIt) {
    const glm::dvec3 center(1.5, -2.0, 0.25);
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    int checked[6] = {};
    for (int i = 0; i < 3000; ++i) {
        const glm::dvec3 d(u(rng), u(rng), u(rng));
        if (glm::length(d) < 1e-3) continue;
        const FaceCoords f = glCubeFace(d);
        const ViewSetup v = cubeFaceView(center, f.face, 256, 0.05, 100.0);
        const glm::dvec4 clip = v.projection * v.view * glm::dvec4(center + 3.0 * d, 1.0);
        ASSERT_GT(clip.w, 0.0) << "in front of face " << f.face;
        // NDC x, y in [-1, 1] are the texel's s, t in [0, 1] stretched: s = (sc / |ma| + 1) / 2.
        EXPECT_NEAR(clip.x / clip.w, f.sc / f.ma, 1e-12) << "face " << f.face;
        EXPECT_NEAR(clip.y / clip.w, f.tc / f.ma, 1e-12) << "face " << f.face;
        ++checked[f.face];
    }
    for (int face = 0; face < 6; ++face) EXPECT_GT(checked[face], 300) << "face " << face << " barely sampled";
}

// Each face is a square 90-degree perspective with reversed-Z depth: near -> 1, far -> 0.
TEST(CubeFaceView, FacesAreSquareNinetyDegreeReversedZ) {
    for (int face = 0; face < 6; ++face) {
        const ViewSetup v = cubeFaceView(glm::dvec3(0.0), face, 512, 0.5, 20.0);
        EXPECT_EQ(v.width, 512);
        EXPECT_EQ(v.height, 512);
        EXPECT_DOUBLE_EQ(v.projection[0][0], 1.0) << "tan(45 deg) = 1";
        EXPECT_DOUBLE_EQ(v.projection[1][1], 1.0);
        auto depthAt = [&](double distance) {
            const glm::dvec4 c = v.projection * glm::dvec4(0.0, 0.0, -distance, 1.0);
            return c.z / c.w;
        };
        EXPECT_NEAR(depthAt(0.5), 1.0, 1e-12);
        EXPECT_NEAR(depthAt(20.0), 0.0, 1e-12);
    }
}

}  // namespace
}  // namespace gbr
