// Strategy tiled with its lights culled on the GPU (--culling gpu): the classic tiled deferred
// design, one workgroup per tile, one invocation per pixel, with no depth readback, no CPU
// binning and no list in memory.
//  1. Each invocation decodes its pixel (common/gbuffer.glsl, either layout); the workgroup
//     reduces the shading-space bounding box of its covered pixels' positions in shared memory.
//  2. The point, then the spot lights are walked in the light table's order in batches of one
//     light per invocation: each tests its light's reach sphere (the one insideReach tests per
//     pixel) against the box and sets its bit in a shared mask, so the batch's list is the
//     mask's set bits, in ascending order, with no cap.
//  3. Every invocation walks the mask's set bits (the same for the whole workgroup, so no SIMD
//     lane waits on another's list) and evaluates the lights that reach its pixel with the
//     shading of common/shading.glsl, in the light table's order: the sum deferred-naive makes.
// The box holds every shaded point of the tile (its corners are the positions' own minima and
// maxima), so a light whose sphere misses the box reaches none of them: padded for the
// rounding of the two distance sums, the test never drops a light insideReach keeps
// (docs/light-culling.md, "Culling on the GPU").
#include "common/bindings.glsl"
#include "common/scene_data.glsl"
#include "common/shading.glsl"
#include "common/gbuffer.glsl"

#ifndef GBR_TILE_SIZE
#define GBR_TILE_SIZE 16
#endif
#define GBR_BATCH (GBR_TILE_SIZE * GBR_TILE_SIZE)   // lights tested per batch: one per invocation
#define GBR_BATCH_WORDS ((GBR_BATCH + 31) / 32)

layout(local_size_x = GBR_TILE_SIZE, local_size_y = GBR_TILE_SIZE) in;

// The lighting pass's targets: what deferred_lighting.frag writes at a covered pixel, and the
// clear values (background, alpha 0; terms 0) at the others.
layout(binding = 0, rgba32f) uniform writeonly image2D u_radiance;
#ifdef GBR_WRITE_TERMS
layout(binding = 1, rgba32f) uniform writeonly image2D u_term_ambient;
layout(binding = 2, rgba32f) uniform writeonly image2D u_term_diffuse;
layout(binding = 3, rgba32f) uniform writeonly image2D u_term_specular;
layout(binding = 4, rgba32f) uniform writeonly image2D u_term_emission;
layout(binding = 5, rgba32f) uniform writeonly image2D u_term_lights;
#endif

// As deferred_lighting.frag: the pixel-light pairs evaluated, 64 bits in two words.
layout(std430, binding = GBR_BINDING_COUNTERS) buffer Counters {
    uint u_pairs_lo;
    uint u_pairs_hi;
};
// Per tile (ty * tiles_x + tx), how many lights its lists held: --stats and --explain.
layout(std430, binding = GBR_BINDING_TILE_LISTED) writeonly buffer TileListed {
    uint u_tile_listed[];
};

uniform uvec2 u_size;  // the target's pixels

shared uint s_lo[3];   // the box of the tile's shaded positions, as orderedBits
shared uint s_hi[3];
shared uint s_covered;
// Three masks in rotation: batch b fills mask b % 3 and clears mask (b + 1) % 3, whose last
// readers (batch b - 2) all passed batch b - 1's barrier, so one barrier a batch suffices.
shared uint s_mask[3][GBR_BATCH_WORDS];

// A float's bits mapped so that unsigned order is the floats' order (-0 just below +0).
uint orderedBits(float f) {
    uint b = floatBitsToUint(f);
    return (b & 0x80000000u) != 0u ? ~b : b | 0x80000000u;
}
float orderedFloat(uint u) { return uintBitsToFloat((u & 0x80000000u) != 0u ? u & 0x7fffffffu : ~u); }

// Whether a reach sphere (xyz centre, w squared radius) can hold a point of the box [lo, hi].
// Per axis the box's outside distance, rounded, is at most any of its points' rounded
// distance (rounding is monotonic), so it is at most insideReach's dot(v, v) for every shaded
// point; the pad covers the two sums' different rounding and association (a few ulps each).
bool sphereMeetsBox(vec4 sphere, vec3 lo, vec3 hi) {
    vec3 outside = max(lo - sphere.xyz, vec3(0.0)) + max(sphere.xyz - hi, vec3(0.0));
    return dot(outside, outside) <= sphere.w * 1.0001 + 1e-30;
}

// Lights [begin, end) of `kind` (a constant at each call: the point lights' code has no cone),
// batch after batch; `batch` counts batches over the calls (the mask rotation), `listed` the
// lights listed for the tile. Every invocation of the workgroup calls it alike.
void shadeBatches(uint kind, uint begin, uint end, vec3 lo, vec3 hi, bool covered, Surface s, GpuMaterial m,
                  inout LightingTerms terms, inout uint batch, inout uint listed) {
    uint local = gl_LocalInvocationIndex;
    for (uint first = begin; first < end; first += uint(GBR_BATCH)) {
        uint fill = batch % 3u;
        if (local < uint(GBR_BATCH_WORDS)) s_mask[(batch + 1u) % 3u][local] = 0u;
        uint i = first + local;
        if (i < end && sphereMeetsBox(lightReachAt(i), lo, hi)) atomicOr(s_mask[fill][local >> 5], 1u << (local & 31u));
        barrier();
        for (uint w = 0u; w < uint(GBR_BATCH_WORDS); ++w) {
            uint listed_bits = s_mask[fill][w];
            listed += uint(bitCount(listed_bits));
            uint base = first + 32u * w;
            // The listed lights that reach this pixel, as a mask (a loop whose bound is the
            // workgroup's), then the full evaluation of its set bits: a SIMD group runs that
            // loop as often as its busiest lane needs, not once per listed light.
            uint reaching = 0u;
            while (listed_bits != 0u) {
                uint j = takeLowestBit(listed_bits);
                reaching |= insideReach(base + j, s.position) << j;
#ifdef GBR_LONG_LIGHT_LOOPS
                if (listed_bits != 0u) {
                    j = takeLowestBit(listed_bits);
                    reaching |= insideReach(base + j, s.position) << j;
                }
#endif
            }
            if (!covered) reaching = 0u;
            while (reaching != 0u) {
                addLocalLight(lightAt(base + takeLowestBit(reaching)), kind, s, m, terms);
#ifdef GBR_LONG_LIGHT_LOOPS
                // Two lights an iteration in both loops: llvmpipe's 65535 loop iterations in all
                // then hold N / 256 + N / 32 + N / 2 + N / 2 for N lights (about 63,000 all
                // listed and reaching one pixel; the plain form's 2 N + ... holds 32,000).
                if (reaching != 0u) addLocalLight(lightAt(base + takeLowestBit(reaching)), kind, s, m, terms);
#endif
            }
        }
        ++batch;
    }
}

void main() {
    ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
    bool inside = all(lessThan(uvec2(pixel), u_size));
    uint local = gl_LocalInvocationIndex;
    if (local == 0u) {
        s_lo[0] = s_lo[1] = s_lo[2] = 0xffffffffu;
        s_hi[0] = s_hi[1] = s_hi[2] = 0u;
        s_covered = 0u;
    }
    if (local < uint(GBR_BATCH_WORDS)) s_mask[0][local] = 0u;
    barrier();
    Surface s;
    bool covered = inside && readGBuffer(pixel, s);
    if (covered) {
        atomicMin(s_lo[0], orderedBits(s.position.x));
        atomicMin(s_lo[1], orderedBits(s.position.y));
        atomicMin(s_lo[2], orderedBits(s.position.z));
        atomicMax(s_hi[0], orderedBits(s.position.x));
        atomicMax(s_hi[1], orderedBits(s.position.y));
        atomicMax(s_hi[2], orderedBits(s.position.z));
        atomicOr(s_covered, 1u);
    } else {
        // Defined values for the lanes that shade nothing (their sums are never stored).
        s.position = s.normal = s.to_eye = s.diffuse_color = s.emission = vec3(0.0);
        s.material = 0u;
        s.metallic_roughness = vec2(0.0);
    }
    barrier();
    uvec2 tile = gl_WorkGroupID.xy;
    uint tile_index = tile.y * gl_NumWorkGroups.x + tile.x;
    if (s_covered == 0u) {  // the same for the whole workgroup: a background tile lists nothing
        if (local == 0u) u_tile_listed[tile_index] = 0u;
        if (inside) {
            imageStore(u_radiance, pixel, vec4(u_background.rgb, 0.0));
#ifdef GBR_WRITE_TERMS
            imageStore(u_term_ambient, pixel, vec4(0.0));
            imageStore(u_term_diffuse, pixel, vec4(0.0));
            imageStore(u_term_specular, pixel, vec4(0.0));
            imageStore(u_term_emission, pixel, vec4(0.0));
            imageStore(u_term_lights, pixel, vec4(0.0));
#endif
        }
        return;
    }
    vec3 lo = vec3(orderedFloat(s_lo[0]), orderedFloat(s_lo[1]), orderedFloat(s_lo[2]));
    vec3 hi = vec3(orderedFloat(s_hi[0]), orderedFloat(s_hi[1]), orderedFloat(s_hi[2]));

    GpuMaterial m = surfaceMaterial(s);
    LightingTerms terms = unlitTerms(s, m);
    uint evaluated = 0u;
#ifdef GBR_HAS_DIRECTIONAL
    for (uint i = lightsBegin(GBR_LIGHT_DIRECTIONAL); i < lightsEnd(GBR_LIGHT_DIRECTIONAL); ++i)
        addDirectionalLight(lightAt(i), s, m, terms);
    evaluated += lightsEnd(GBR_LIGHT_DIRECTIONAL) - lightsBegin(GBR_LIGHT_DIRECTIONAL);
#endif
    uint batch = 0u, listed = 0u;
#ifdef GBR_HAS_POINT
    shadeBatches(GBR_LIGHT_POINT, lightsBegin(GBR_LIGHT_POINT), lightsEnd(GBR_LIGHT_POINT), lo, hi, covered, s, m,
                 terms, batch, listed);
#endif
#ifdef GBR_HAS_SPOT
    shadeBatches(GBR_LIGHT_SPOT, lightsBegin(GBR_LIGHT_SPOT), lightsEnd(GBR_LIGHT_SPOT), lo, hi, covered, s, m,
                 terms, batch, listed);
#endif
    if (local == 0u) u_tile_listed[tile_index] = listed;
    if (!inside) return;
    if (!covered) {
        imageStore(u_radiance, pixel, vec4(u_background.rgb, 0.0));
#ifdef GBR_WRITE_TERMS
        imageStore(u_term_ambient, pixel, vec4(0.0));
        imageStore(u_term_diffuse, pixel, vec4(0.0));
        imageStore(u_term_specular, pixel, vec4(0.0));
        imageStore(u_term_emission, pixel, vec4(0.0));
        imageStore(u_term_lights, pixel, vec4(0.0));
#endif
        return;
    }
    // Each pixel evaluates its tile's listed lights (the SIMD group runs them all).
    evaluated += listed;
    uint before = atomicAdd(u_pairs_lo, evaluated);
    if (before + evaluated < before) atomicAdd(u_pairs_hi, 1u);
    imageStore(u_radiance, pixel, vec4(finiteRadiance(totalRadiance(terms)), 1.0));
#ifdef GBR_WRITE_TERMS
    imageStore(u_term_ambient, pixel, vec4(finiteRadiance(terms.ambient), 1.0));
    imageStore(u_term_diffuse, pixel, vec4(finiteRadiance(terms.diffuse), 1.0));
    imageStore(u_term_specular, pixel, vec4(finiteRadiance(terms.specular), 1.0));
    imageStore(u_term_emission, pixel, vec4(finiteRadiance(terms.emission), 1.0));
#ifdef GBR_HAS_SHADOWS
    imageStore(u_term_lights, pixel, vec4(float(evaluated), float(g_shadowed_lights), 0.0, 1.0));
#else
    imageStore(u_term_lights, pixel, vec4(float(evaluated), 0.0, 0.0, 1.0));
#endif
#endif
}
