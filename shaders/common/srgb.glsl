// The sRGB transfer function (IEC 61966-2-1), exact and piecewise, as engine/image/tonemap.cpp's
// srgbEncode and srgbDecode: the display encoding (common/display.glsl) and the compact
// G-buffer's 8- and 16-bit colours (common/gbuffer.glsl) share it.

// srgbEncode: inputs outside [0, 1] (and NaN, as 0) clamped first.
float srgbEncode(float linear) {
    float v = clamp(isnan(linear) ? 0.0 : linear, 0.0, 1.0);
    return v <= 0.0031308 ? 12.92 * v : 1.055 * pow(v, 1.0 / 2.4) - 0.055;
}

// srgbDecode: for encoded values in [0, 1].
float srgbDecode(float s) {
    return s <= 0.04045 ? s / 12.92 : pow((s + 0.055) / 1.055, 2.4);
}
