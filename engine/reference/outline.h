// The toon outline in the reference (SPEC 4.2, 8): the rule of util/outline_rule.h applied in
// double to the reference's own per-sample view distances and shading normals, mirroring
// shaders/outline.frag line for line (the same order of tests, the same "which side" rules),
// so a pixel is outlined here exactly when the GL pass outlines it, up to float rounding
// where a quantity lies at a threshold (docs/accuracy.md).
#pragma once

#include "scene/scene.h"

#include <glm/glm.hpp>

namespace gbr::reference {

// What the rule reads at one sample: the G-buffer's depth and normal, in double.
struct OutlineSample {
    double distance = 0.0;   // view distance dot(p - eye, forward) of the opaque surface; 0 = background
    glm::dvec3 normal{0.0};  // the shading normal (normal map applied, facing the viewer): the G-buffer's
};

class OutlineRule {
public:
    // For `outline` on the grid of `samples` x the image (the GL path renders N times larger
    // and asks for N x width_px: render/supersample.cpp), under an orthographic camera or not.
    static OutlineRule make(const Outline& outline, int samples, bool orthographic);

    int width() const { return width_; }  // in samples, 1..kMaxOutlineWidthPx
    const glm::dvec3& color() const { return color_; }

    // Whether sample (x, y) of a grid_w x grid_h grid takes the outline colour; at(x, y)
    // gives the OutlineSample of any sample inside the grid.
    template <class At>
    bool outlined(int x, int y, int grid_w, int grid_h, const At& at) const {
        const OutlineSample p = at(x, y);
        if (!(p.distance > 0.0)) return false;  // background: the outline lies on surfaces only
        const double q = planarDepth(p.distance);
        const double scale = orthographic_ ? p.distance : q;
        for (int k = 1; k <= width_; ++k) {
            for (int axis = 0; axis < 2; ++axis) {
                const int dx = axis == 0 ? k : 0, dy = axis == 0 ? 0 : k;
                const bool lo_in = x - dx >= 0 && y - dy >= 0;
                const bool hi_in = x + dx < grid_w && y + dy < grid_h;
                // Outside the image a neighbour reads as p itself (no silhouette, no crease).
                const OutlineSample lo = lo_in ? at(x - dx, y - dy) : p;
                const OutlineSample hi = hi_in ? at(x + dx, y + dy) : p;
                // Silhouette against the background.
                if (!(lo.distance > 0.0) || !(hi.distance > 0.0)) return true;
                // Depth step: both samples behind the plane through p (its near side only).
                const double second = planarDepth(lo.distance) + planarDepth(hi.distance) - 2.0 * q;
                if (lo_in && hi_in && second < -depth_threshold_ * scale) return true;
                // Crease: the normal turns by more than the angle, p not behind the other side.
                if ((glm::dot(p.normal, lo.normal) < crease_cos_ && p.distance <= lo.distance * near_side_) ||
                    (glm::dot(p.normal, hi.normal) < crease_cos_ && p.distance <= hi.distance * near_side_))
                    return true;
            }
        }
        return false;
    }

private:
    // Affine in screen space across any plane, larger nearer (outline.frag: planarDepth).
    double planarDepth(double distance) const { return orthographic_ ? -distance : 1.0 / distance; }

    int width_ = 1;
    bool orthographic_ = false;
    double depth_threshold_ = 0.0;
    double crease_cos_ = 1.0;
    double near_side_ = 1.0;
    glm::dvec3 color_{0.0};
};

}  // namespace gbr::reference
