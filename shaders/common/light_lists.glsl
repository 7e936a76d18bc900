// Per-tile or per-cluster light lists (strategies tiled and clustered): the lists the CPU
// culler built (engine/lighting/light_binning.h), compacted with a prefix sum so no list can
// overflow, and the loop that shades a surface with its cell's list. Directional lights reach
// everything and are never listed: every pixel evaluates them first.
// Needs common/shading.glsl. GBR_LIGHT_LISTS is 1 (tiled) or 2 (clustered).

layout(binding = GBR_UNIT_LIGHT_CELLS) uniform usamplerBuffer u_light_cells;     // (offset, count) per cell
layout(binding = GBR_UNIT_LIGHT_INDICES) uniform usamplerBuffer u_light_indices; // every list, cell after cell

uint listedLight(uint entry) { return texelFetch(u_light_indices, int(entry)).x; }

uniform uvec2 u_tile_count;  // tiles in x and y
#if GBR_LIGHT_LISTS == 2
uniform int u_slices;
uniform float u_slice_scale;  // slice = floor(log(depth) * scale + bias), clamped
uniform float u_slice_bias;
#endif

// The cell of a pixel whose surface lies at view-axis distance `depth` (clusters only).
uint lightCell(ivec2 pixel, float depth) {
    uvec2 tile = uvec2(pixel) / uint(GBR_TILE_SIZE);
    uint cell = tile.y * u_tile_count.x + tile.x;
#if GBR_LIGHT_LISTS == 2
    // Clamped as a float, before the conversion: a depth of zero or below (an orthographic
    // camera's near plane lets geometry through up to a depth step behind it) takes the first
    // slice instead of an undefined log() and int().
    int slice = int(clamp(floor(log(max(depth, 1e-30)) * u_slice_scale + u_slice_bias), 0.0, float(u_slices - 1)));
    cell += uint(slice) * u_tile_count.x * u_tile_count.y;
#endif
    return cell;
}

// For list entry k of `list` (offset, count) as bit 0: x whether its light reaches p, y
// whether it is a spot light; entries from the list's end on count as (0, 0).
uvec2 listedBits(uvec2 list, uint k, vec3 p) {
    if (k >= list.y) return uvec2(0u);
    uint index = listedLight(list.x + k);
    return uvec2(insideReach(index, p), uint(index >= lightsBegin(GBR_LIGHT_SPOT)));
}

// listedBits of entries k .. k + 3 as bits 0 .. 3, written out (no loop) so that the
// long form's loop takes a quarter of the iterations (see addReachingLights).
uvec2 listedBits4(uvec2 list, uint k, vec3 p) {
    return listedBits(list, k, p) | listedBits(list, k + 1u, p) << 1 | listedBits(list, k + 2u, p) << 2 |
           listedBits(list, k + 3u, p) << 3;
}

// Evaluates list entries base + j for the set bits j of `bits`, lowest first, as lights of
// `kind` (a constant at each call, so the point lights' loop has no cone).
void addListedLights(uint base, uint bits, uint kind, Surface s, GpuMaterial m, inout LightingTerms terms) {
    while (bits != 0u) {
        addLocalLight(lightAt(listedLight(base + takeLowestBit(bits))), kind, s, m, terms);
#ifdef GBR_LONG_LIGHT_LOOPS
        if (bits != 0u) addLocalLight(lightAt(listedLight(base + takeLowestBit(bits))), kind, s, m, terms);
#endif
    }
}

// shadeAllLights with the cell's list instead of every light; `evaluated` counts the lights
// actually evaluated (the dump's light-count channel, the --stats pair count).
LightingTerms shadeListedLights(Surface s, uint cell, out uint evaluated) {
    GpuMaterial m = surfaceMaterial(s);  // per-pixel metallic and roughness too
    LightingTerms terms = unlitTerms(s, m);
    evaluated = 0u;
#ifdef GBR_HAS_DIRECTIONAL
    addDirectionalLightsOfKind(s, m, terms);
    evaluated += lightsEnd(GBR_LIGHT_DIRECTIONAL) - lightsBegin(GBR_LIGHT_DIRECTIONAL);
#endif
#if defined(GBR_HAS_POINT) || defined(GBR_HAS_SPOT)
    // As addReachingLights, over the list's entries: 32 reach tests into a mask, then the
    // full evaluation of the set bits. A list is ascending, so its point lights come before
    // its spot lights, and evaluating a group's points, then its spots keeps the order.
    uvec2 list = texelFetch(u_light_cells, int(cell)).xy;
    for (uint first = 0u; first < list.y; first += 32u) {
        uvec2 bits = uvec2(0u);  // x: reaching, y: spot lights
#ifdef GBR_LONG_LIGHT_LOOPS
        for (uint j = 0u; j < 32u; j += 4u) bits |= listedBits4(list, first + j, s.position) << j;
#else
        uint count = min(32u, list.y - first);
        for (uint j = 0u; j < count; ++j) bits |= listedBits(list, first + j, s.position) << j;
#endif
#ifdef GBR_HAS_POINT
        addListedLights(list.x + first, bits.x & ~bits.y, GBR_LIGHT_POINT, s, m, terms);
#endif
#ifdef GBR_HAS_SPOT
        addListedLights(list.x + first, bits.x & bits.y, GBR_LIGHT_SPOT, s, m, terms);
#endif
    }
    evaluated += list.y;
#endif
    return terms;
}
