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
// whether it is a spot light, z whether it casts a shadow (with GBR_HAS_UNSHADOWED: each
// kind's casting lights come first in its run, common/shading.glsl castingEnd); entries from
// the list's end on count as (0, 0, 0).
uvec3 listedBits(uvec2 list, uint k, vec3 p) {
    if (k >= list.y) return uvec3(0u);
    uint index = listedLight(list.x + k);
    bool spot = index >= lightsBegin(GBR_LIGHT_SPOT);
#if defined(GBR_HAS_SHADOWS) && defined(GBR_HAS_UNSHADOWED)
    uint casts = uint(index < castingEnd(spot ? GBR_LIGHT_SPOT : GBR_LIGHT_POINT));
#else
    uint casts = 0u;
#endif
    return uvec3(insideReach(index, p), uint(spot), casts);
}

// listedBits of entries k .. k + 3 as bits 0 .. 3, written out (no loop) so that the
// long form's loop takes a quarter of the iterations (see addReachingLights).
uvec3 listedBits4(uvec2 list, uint k, vec3 p) {
    return listedBits(list, k, p) | listedBits(list, k + 1u, p) << 1 | listedBits(list, k + 2u, p) << 2 |
           listedBits(list, k + 3u, p) << 3;
}

// Evaluates list entries base + j for the set bits j of `bits`, lowest first, as lights of
// `kind` (a constant at each call, so the point lights' loop has no cone); `may_cast` (a
// constant) false compiles the shadow lookup out.
void addListedLights(uint base, uint bits, uint kind, Surface s, GpuMaterial m, inout LightingTerms terms,
                     bool may_cast) {
    while (bits != 0u) {
        addLocalLight(lightAt(listedLight(base + takeLowestBit(bits))), kind, s, m, terms, may_cast);
#ifdef GBR_LONG_LIGHT_LOOPS
        if (bits != 0u) addLocalLight(lightAt(listedLight(base + takeLowestBit(bits))), kind, s, m, terms, may_cast);
#endif
    }
}

// A group's reaching lights of one kind: with GBR_HAS_UNSHADOWED the casting ones (lower
// indices, so the order stays ascending) with the lookup, then the others without it.
void addListedLightsOfKind(uint base, uint reaching, uint casting, uint kind, Surface s, GpuMaterial m,
                           inout LightingTerms terms) {
#if defined(GBR_HAS_SHADOWS) && defined(GBR_HAS_UNSHADOWED)
    addListedLights(base, reaching & casting, kind, s, m, terms, true);
    addListedLights(base, reaching & ~casting, kind, s, m, terms, false);
#else
    addListedLights(base, reaching, kind, s, m, terms, true);
#endif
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
        uvec3 bits = uvec3(0u);  // x: reaching, y: spot lights, z: casting
#ifdef GBR_LONG_LIGHT_LOOPS
        for (uint j = 0u; j < 32u; j += 4u) bits |= listedBits4(list, first + j, s.position) << j;
#else
        uint count = min(32u, list.y - first);
        for (uint j = 0u; j < count; ++j) bits |= listedBits(list, first + j, s.position) << j;
#endif
#ifdef GBR_HAS_POINT
        addListedLightsOfKind(list.x + first, bits.x & ~bits.y, bits.z, GBR_LIGHT_POINT, s, m, terms);
#endif
#ifdef GBR_HAS_SPOT
        addListedLightsOfKind(list.x + first, bits.x & bits.y, bits.z, GBR_LIGHT_SPOT, s, m, terms);
#endif
    }
    evaluated += list.y;
#endif
    return terms;
}
