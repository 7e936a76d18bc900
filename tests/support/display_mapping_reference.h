// The display mappings of docs/viewer.md computed on the CPU in double, written from that
// document (not from shaders/debug_view.frag or tonemap.frag), for the tests of gbr view's
// GPU passes: what each view's pixel must be, given the dump's channels at that pixel.
#pragma once

#include "frame/display_view.h"
#include "image/tonemap.h"
#include "scene/scene.h"

#include <glm/glm.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <string>
#include <vector>

namespace gbr::test {

using Rgb8 = std::array<int, 3>;

// docs/viewer.md, "Scales": the scene's box, the depth range of its bounding sphere along
// the view axis, the frame's light count.
struct ViewScales {
    glm::dvec3 box_min{0.0}, box_max{0.0};
    double depth_near = 0.0, depth_far = 0.0, light_scale = 1.0;
    double shadow_scale = 1.0;  // shadowed: the lights that cast (each kept one gets a map), at least 1
    ToneMapping encoding;
};

inline ViewScales viewScalesOf(const Scene& scene, const Camera& camera, std::size_t lights) {
    ViewScales s;
    bool first = true;
    for (const Instance& instance : scene.instances)
        for (const Vertex& v : scene.meshes[std::size_t(instance.mesh)].vertices) {
            const glm::dvec3 p(instance.transform * glm::dvec4(glm::dvec3(v.position), 1.0));
            s.box_min = first ? p : glm::min(s.box_min, p);
            s.box_max = first ? p : glm::max(s.box_max, p);
            first = false;
        }
    const glm::dvec3 centre = 0.5 * (s.box_min + s.box_max);
    const double r = 0.5 * glm::length(s.box_max - s.box_min);
    const double zc = glm::dot(centre - camera.position, glm::normalize(camera.forward));
    s.depth_near = std::max(camera.near, zc - r);
    s.depth_far = zc + r;
    if (!(s.depth_far > s.depth_near)) s.depth_far = s.depth_near + std::max(r, camera.near);
    s.light_scale = double(std::max<std::size_t>(lights, 1));
    std::size_t casting = 0;
    for (const Light& l : scene.lights) casting += l.shadow.casts;
    s.shadow_scale = double(std::max<std::size_t>(casting, 1));
    s.encoding = {scene.image.tonemap, scene.image.exposure};
    return s;
}

// The dump's channels at one pixel (SPEC 7); `surface` as the dump marks it (material >= 0).
struct DumpPixel {
    glm::dvec3 albedo{0.0}, normal{0.0}, position{0.0};
    double z = std::numeric_limits<double>::infinity();
    double material = -1.0;
    glm::dvec3 ambient{0.0}, diffuse{0.0}, specular{0.0};
    double lights = 0.0;
    double shadowed = 0.0;  // SPEC 7's shadowed: 0 where no light casts
    bool surface() const { return material >= 0.0; }
};

inline int code8(double v) { return int(quantize8(v)); }
inline Rgb8 code8(const glm::dvec3& v) { return {code8(v.x), code8(v.y), code8(v.z)}; }

// Black at 0; blue, cyan, green, yellow, red at t = 0, 1/4, 1/2, 3/4, 1, linear between.
inline glm::dvec3 heatRamp(double t) {
    const glm::dvec3 stops[5] = {{0, 0, 1}, {0, 1, 1}, {0, 1, 0}, {1, 1, 0}, {1, 0, 0}};
    const double s = std::clamp(t, 0.0, 1.0) * 4.0;
    const int i = std::min(int(std::floor(s)), 3);
    return glm::mix(stops[i], stops[i + 1], s - i);
}

inline Rgb8 expectedDisplay(DisplayView view, const DumpPixel& p, const ViewScales& s) {
    auto encoded = [&](const glm::dvec3& linear) {
        return Rgb8{int(encodeDisplay8(linear.x, s.encoding)), int(encodeDisplay8(linear.y, s.encoding)),
                    int(encodeDisplay8(linear.z, s.encoding))};
    };
    switch (view) {
        case DisplayView::Albedo:
            return code8(glm::dvec3(srgbEncode(p.albedo.x), srgbEncode(p.albedo.y), srgbEncode(p.albedo.z)));
        case DisplayView::Normals: return p.surface() ? code8(0.5 * p.normal + 0.5) : Rgb8{0, 0, 0};
        case DisplayView::Positions: {
            if (!p.surface()) return {0, 0, 0};
            glm::dvec3 v;
            for (int c = 0; c < 3; ++c) {
                const double extent = s.box_max[c] - s.box_min[c];
                v[c] = extent > 0.0 ? std::clamp((p.position[c] - s.box_min[c]) / extent, 0.0, 1.0) : 0.5;
            }
            return code8(v);
        }
        case DisplayView::Depth: {
            if (!p.surface()) return {0, 0, 0};
            const double g = 1.0 - std::clamp((p.z - s.depth_near) / (s.depth_far - s.depth_near), 0.0, 1.0);
            return code8(glm::dvec3(g));
        }
        case DisplayView::Ambient: return encoded(p.ambient);
        case DisplayView::Diffuse: return encoded(p.diffuse);
        case DisplayView::Specular: return encoded(p.specular);
        case DisplayView::LightCount:
        case DisplayView::Shadowed: {
            const double c = view == DisplayView::LightCount ? p.lights : p.shadowed;
            const double scale = view == DisplayView::LightCount ? s.light_scale : s.shadow_scale;
            if (!(c > 0.0)) return {0, 0, 0};
            const double t = std::log2(1.0 + c) / std::log2(1.0 + scale);
            return t > 1.0 ? Rgb8{255, 255, 255} : code8(heatRamp(t));
        }
        case DisplayView::Final: break;
    }
    return {0, 0, 0};
}

// The legend of the light-count view (docs/viewer.md), at top-down pixel (x, y) of w x h.
enum class LegendPart { None, Bar, Labels };

inline LegendPart legendPartOf(int x, int y, int w, int h) {
    if (w < kLegendMinWidth || h < kLegendMinHeight) return LegendPart::None;
    const int from_bottom = h - 1 - y;  // window row of the pixel
    if (from_bottom >= kLegendHeight) return LegendPart::None;
    const bool bar = from_bottom >= kLegendBarBottom && from_bottom < kLegendBarBottom + kLegendBarHeight &&
                     x >= kLegendMargin && x < w - kLegendMargin;
    return bar ? LegendPart::Bar : LegendPart::Labels;
}

inline Rgb8 legendBarColor(int x, int w) {
    return code8(heatRamp((x + 0.5 - kLegendMargin) / double(w - 2 * kLegendMargin)));
}

// How an 8-bit image differs from the expected one: pixels with a channel more than
// `tolerance` code values off, and the largest difference.
struct DisplayDifference {
    std::size_t pixels_over = 0;
    int largest = 0;
    std::string first;  // "x,y: got r g b, expected r g b" of the first pixel over
};

inline void addPixel(DisplayDifference& d, int x, int y, const Rgb8& got, const Rgb8& want, int tolerance) {
    int diff = 0;
    for (int c = 0; c < 3; ++c) diff = std::max(diff, std::abs(got[c] - want[c]));
    d.largest = std::max(d.largest, diff);
    if (diff <= tolerance) return;
    if (d.pixels_over++ == 0)
        d.first = std::to_string(x) + "," + std::to_string(y) + ": got " + std::to_string(got[0]) + " " +
                  std::to_string(got[1]) + " " + std::to_string(got[2]) + ", expected " + std::to_string(want[0]) +
                  " " + std::to_string(want[1]) + " " + std::to_string(want[2]);
}

}  // namespace gbr::test
