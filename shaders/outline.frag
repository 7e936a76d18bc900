// Toon outline (SPEC 4.2): pixels at depth or normal discontinuities of the G-buffer take the
// outline colour. Edges are drawn on the nearer side, `u_outline_width` pixels wide; the
// thresholds come from engine/util/outline_rule.h (shared with the CPU reference) as uniforms.
#include "common/bindings.glsl"
#include "common/scene_data.glsl"
#include "common/shading.glsl"
#include "common/gbuffer.glsl"

uniform vec4 u_outline_color;      // rgb
uniform int u_outline_width;       // pixels, >= 1
uniform float u_depth_threshold;   // relative step of the planar depth extrapolation
uniform float u_crease_cos;        // cos of the smallest normal angle that is an edge
uniform float u_near_side;         // p is not behind a sample at distance d: dist <= d * this

layout(location = 0) out vec4 o_radiance;

// Distance along the view axis at `pixel` from the reversed-Z depth d (> 0 on surfaces).
float viewDistance(ivec2 pixel, float d) {
    vec2 ndc = (vec2(pixel) + 0.5) * u_viewport.zw * 2.0 - 1.0;
    vec4 v = u_inverse_projection * vec4(ndc, d, 1.0);
    return -v.z / v.w;
}

// A quantity affine in screen space across any plane, larger nearer: 1 / distance under a
// perspective camera, -distance under an orthographic one. Its second difference is zero on
// flat surfaces at any slant, so only real steps register.
float planarDepth(float distance) {
    return u_params.y == 1.0 ? -distance : 1.0 / distance;
}

void main() {
    ivec2 p = ivec2(gl_FragCoord.xy);
    ivec2 size = ivec2(u_viewport.xy);
    float d = readGBufferDepth(p);
    if (d <= 0.0) discard;  // background: the outline lies on surfaces only
    float dist = viewDistance(p, d);
    float q = planarDepth(dist);
    float scale = u_params.y == 1.0 ? dist : q;
    vec3 n = readGBufferNormal(p);
    const ivec2 kAxes[2] = ivec2[2](ivec2(1, 0), ivec2(0, 1));
    for (int k = 1; k <= u_outline_width; ++k) {
        for (int a = 0; a < 2; ++a) {
            ivec2 lo = p - kAxes[a] * k, hi = p + kAxes[a] * k;
            bool lo_in = all(greaterThanEqual(lo, ivec2(0))) && all(lessThan(lo, size));
            bool hi_in = all(greaterThanEqual(hi, ivec2(0))) && all(lessThan(hi, size));
            float d_lo = lo_in ? readGBufferDepth(lo) : d;
            float d_hi = hi_in ? readGBufferDepth(hi) : d;
            // Silhouette against the background.
            if (d_lo <= 0.0 || d_hi <= 0.0) {
                o_radiance = vec4(u_outline_color.rgb, 1.0);
                return;
            }
            float dist_lo = lo_in ? viewDistance(lo, d_lo) : dist;
            float dist_hi = hi_in ? viewDistance(hi, d_hi) : dist;
            // Depth step: the samples fall behind the plane through p (near side only). Needs
            // both samples, so the image border never reads as an edge.
            float second = planarDepth(dist_lo) + planarDepth(dist_hi) - 2.0 * q;
            if (lo_in && hi_in && second < -u_depth_threshold * scale) {
                o_radiance = vec4(u_outline_color.rgb, 1.0);
                return;
            }
            // Crease: the normal turns by more than the angle, p not behind the other side (0.1%).
            vec3 n_lo = lo_in ? readGBufferNormal(lo) : n;
            vec3 n_hi = hi_in ? readGBufferNormal(hi) : n;
            if ((dot(n, n_lo) < u_crease_cos && dist <= dist_lo * u_near_side) ||
                (dot(n, n_hi) < u_crease_cos && dist <= dist_hi * u_near_side)) {
                o_radiance = vec4(u_outline_color.rgb, 1.0);
                return;
            }
        }
    }
    discard;  // not an edge: the lit radiance stays
}
