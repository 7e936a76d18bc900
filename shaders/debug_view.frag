// Debug views of gbr view (SPEC 10): one G-buffer layer or lighting term of the frame mapped
// to display values, as docs/viewer.md defines each mapping. The source is the decode pass's
// output (world P, N, C_dif) or one layer of the lighting pass's terms; the light-count and
// shadowed views add a colour legend along the bottom of the image.
#include "common/display.glsl"

// As DisplayView in engine/frame/display_view.h.
#define VIEW_ALBEDO 1
#define VIEW_NORMALS 2
#define VIEW_POSITIONS 3
#define VIEW_DEPTH 4
#define VIEW_AMBIENT 5
#define VIEW_DIFFUSE 6
#define VIEW_SPECULAR 7
#define VIEW_LIGHTS 8
#define VIEW_SHADOWED 9

layout(binding = 0) uniform sampler2D u_source;
uniform int u_view;
uniform float u_exposure;      // the term views: the final image's encoding
uniform int u_tonemap;
uniform vec4 u_box_min;        // positions: xyz
uniform vec4 u_box_extent;     // positions: xyz = box_max - box_min
uniform vec4 u_depth_range;    // depth: x = distance shown white, y = distance shown black
uniform float u_light_scale;   // lights, shadowed: the count at the top of the ramp (>= 1)
uniform int u_legend;          // lights, shadowed: 1 draws the legend
uniform vec4 u_size;           // xy = image size in pixels
// Legend geometry in pixels from the bottom-left corner (engine/frame/display_view.h): box
// height, margin, bar bottom, bar height; then the labels' bottom.
uniform vec4 u_legend_box;
uniform float u_label_bottom;

#define kLegendHeight u_legend_box.x
#define kLegendMargin u_legend_box.y
#define kLegendBarBottom u_legend_box.z
#define kLegendBarHeight u_legend_box.w
#define kLabelBottom u_label_bottom
const float kGlyphScale = 2.0;  // labels: 3x5 glyphs at 2 pixels per glyph pixel
const float kGlyphAdvance = 8.0;  // 3 glyph pixels wide, scaled, plus 2 pixels of space

layout(location = 0) out vec4 o_display;

// Black below one light; then blue, cyan, green, yellow, red at t = 0, 1/4, 1/2, 3/4, 1.
vec3 heatRamp(float t) {
    const vec3 stops[5] = vec3[5](vec3(0, 0, 1), vec3(0, 1, 1), vec3(0, 1, 0), vec3(1, 1, 0), vec3(1, 0, 0));
    float s = clamp(t, 0.0, 1.0) * 4.0;
    int i = min(int(floor(s)), 3);
    return mix(stops[i], stops[i + 1], s - float(i));
}

// The colour of a count c against the scale: black for none, white for more than the scale
// (a pixel that evaluated more lights than the frame has), else the ramp at
// log2(1 + c) / log2(1 + scale).
vec3 lightCountColor(float c) {
    if (!(c > 0.0)) return vec3(0.0);
    float t = log2(1.0 + c) / log2(1.0 + u_light_scale);
    return t > 1.0 ? vec3(1.0) : heatRamp(t);
}

// 3x5 digit glyphs, rows top to bottom, 3 bits each, most significant bit on the left.
const int kDigits[10] = int[10](0x7B6F, 0x2C97, 0x73E7, 0x73CF, 0x5BC9, 0x79CF, 0x79EF, 0x7249, 0x7BEF, 0x7BCF);

int digitCount(uint value) {
    int n = 1;
    for (uint v = value; v >= 10u; v /= 10u) ++n;
    return n;
}

float labelWidth(uint value) { return float(digitCount(value)) * kGlyphAdvance - (kGlyphAdvance - 3.0 * kGlyphScale); }

// Whether pixel p (window coordinates) lies on a lit glyph pixel of `value` written from left.
bool onLabel(vec2 p, uint value, float left) {
    vec2 q = (p - vec2(left, kLabelBottom)) / kGlyphScale;  // glyph pixels from the label's corner
    if (q.x < 0.0 || q.y < 0.0 || q.y >= 5.0) return false;
    int n = digitCount(value);
    int k = int(floor(q.x * kGlyphScale / kGlyphAdvance));
    if (k >= n) return false;
    int column = int(floor(q.x - float(k) * kGlyphAdvance / kGlyphScale));
    if (column > 2) return false;
    uint v = value;
    for (int i = n - 1; i > k; --i) v /= 10u;
    int glyph = kDigits[v % 10u];
    int row = 4 - int(floor(q.y));  // glyph rows run top to bottom, window y bottom to top
    return ((glyph >> (14 - (row * 3 + column))) & 1) != 0;
}

// The legend at pixel p, or false where p is outside it.
bool legendColor(vec2 p, out vec3 color) {
    if (p.y >= kLegendHeight) return false;
    float bar_width = u_size.x - 2.0 * kLegendMargin;
    color = vec3(0.0);
    if (p.y >= kLegendBarBottom && p.y < kLegendBarBottom + kLegendBarHeight && p.x >= kLegendMargin &&
        p.x < kLegendMargin + bar_width) {
        color = heatRamp((p.x - kLegendMargin) / bar_width);
        return true;
    }
    uint top = uint(u_light_scale + 0.5);
    uint middle = uint(floor(sqrt(1.0 + u_light_scale) - 1.0 + 0.5));
    float t_middle = log2(1.0 + float(middle)) / log2(1.0 + u_light_scale);
    float middle_left = kLegendMargin + t_middle * bar_width - 0.5 * labelWidth(middle);
    bool lit = onLabel(p, 0u, kLegendMargin) || onLabel(p, top, u_size.x - kLegendMargin - labelWidth(top)) ||
               (middle > 0u && middle < top && onLabel(p, middle, floor(middle_left)));
    if (lit) color = vec3(1.0);
    return true;
}

void main() {
    vec4 s = texelFetch(u_source, ivec2(gl_FragCoord.xy), 0);
    vec3 value = vec3(0.0);
    if (u_view == VIEW_ALBEDO) {
        value = vec3(srgbEncode(s.r), srgbEncode(s.g), srgbEncode(s.b));
    } else if (u_view == VIEW_NORMALS) {
        if (s.w >= 0.0) value = s.xyz * 0.5 + 0.5;  // w = material index, -1 on the background
    } else if (u_view == VIEW_POSITIONS) {
        if (!isinf(s.w))  // w = view-axis distance, +inf on the background
            for (int c = 0; c < 3; ++c)
                value[c] = u_box_extent[c] > 0.0 ? clamp((s[c] - u_box_min[c]) / u_box_extent[c], 0.0, 1.0) : 0.5;
    } else if (u_view == VIEW_DEPTH) {
        if (!isinf(s.w))
            value = vec3(1.0 - clamp((s.w - u_depth_range.x) / (u_depth_range.y - u_depth_range.x), 0.0, 1.0));
    } else if (u_view == VIEW_LIGHTS || u_view == VIEW_SHADOWED) {
        value = lightCountColor(u_view == VIEW_LIGHTS ? s.x : s.y);
        vec3 legend;
        if (u_legend != 0 && legendColor(gl_FragCoord.xy, legend)) value = legend;
    } else {  // a lighting term, encoded like the final image
        value = encodeDisplay8(s.rgb, u_exposure, u_tonemap);
    }
    o_display = vec4(quantize8(value), 1.0);
}
