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
    int slice = clamp(int(floor(log(depth) * u_slice_scale + u_slice_bias)), 0, u_slices - 1);
    cell += uint(slice) * u_tile_count.x * u_tile_count.y;
#endif
    return cell;
}

// reachBits4 for list entries k .. k + 3 of `list` (offset, count).
uint listedReachBits4(uvec2 list, uint k, vec3 p) {
    uint bits = 0u;
    if (k < list.y) bits |= insideReach(listedLight(list.x + k), p);
    if (k + 1u < list.y) bits |= insideReach(listedLight(list.x + k + 1u), p) << 1;
    if (k + 2u < list.y) bits |= insideReach(listedLight(list.x + k + 2u), p) << 2;
    if (k + 3u < list.y) bits |= insideReach(listedLight(list.x + k + 3u), p) << 3;
    return bits;
}

// shadeAllLights with the cell's list instead of every light; `evaluated` counts the lights
// actually evaluated (the dump's light-count channel, the --stats pair count).
LightingTerms shadeListedLights(Surface s, uint cell, out uint evaluated) {
    GpuMaterial m = surfaceMaterial(s);  // per-pixel metallic and roughness too
    LightingTerms terms = unlitTerms(s, m);
    evaluated = 0u;
#ifdef GBR_HAS_DIRECTIONAL
    for (uint i = 0u; i < u_light_ranges.x; ++i)
        addDirectLight(lightAt(i).direction_one_minus_cos_cutoff.xyz,
                       lightAt(i).intensity_exponent.rgb, 1.0, s, m, terms);
    evaluated += u_light_ranges.x;
#endif
#if defined(GBR_HAS_POINT) || defined(GBR_HAS_SPOT)
    // As addReachingLights, over the list's entries: 32 reach tests into a mask, then the
    // full evaluation of the set bits, in list (ascending) order.
    uvec2 list = texelFetch(u_light_cells, int(cell)).xy;
    for (uint first = 0u; first < list.y; first += 32u) {
        uint reaching = 0u;
#ifdef GBR_LONG_LIGHT_LOOPS
        for (uint j = 0u; j < 32u; j += 4u) reaching |= listedReachBits4(list, first + j, s.position) << j;
        while (reaching != 0u) {
            uint index = listedLight(list.x + first + takeLowestBit(reaching));
            addPointOrSpot(lightAt(index), index >= u_light_ranges.y, s, m, terms);
            if (reaching != 0u) {
                index = listedLight(list.x + first + takeLowestBit(reaching));
                addPointOrSpot(lightAt(index), index >= u_light_ranges.y, s, m, terms);
            }
        }
#else
        uint count = min(32u, list.y - first);
        for (uint j = 0u; j < count; ++j)
            reaching |= insideReach(listedLight(list.x + first + j), s.position) << j;
        while (reaching != 0u) {
            uint index = listedLight(list.x + first + takeLowestBit(reaching));
            addPointOrSpot(lightAt(index), index >= u_light_ranges.y, s, m, terms);
        }
#endif
    }
    evaluated += list.y;
#endif
    return terms;
}
