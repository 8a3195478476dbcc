#version 460
#extension GL_GOOGLE_include_directive : require
// The nearest visual word of each feature (engine/index/vocabulary.h), computed exactly as
// the CPU's AVX2 kernel does so the words are identical: score = |c|^2 - 2 x.c with x.c
// accumulated by fused multiply-adds in dimension order and the score itself one fused
// multiply-add; the lowest index wins a tie.
//
// Made for CPU Vulkan (lavapipe) as much as GPUs: each invocation keeps its feature in
// registers for the whole scan (it was re-read for every word), and every lane reads the same
// centroid at the same time, so that load is one load and a broadcast instead of a gather.
#extension GL_EXT_buffer_reference : require
#extension GL_EXT_shader_explicit_arithmetic_types_int64 : require
#extension GL_EXT_control_flow_attributes : require
#extension GL_KHR_shader_subgroup_basic : require
#extension GL_KHR_shader_subgroup_ballot : require
#include "shared/assign_push.h"

layout(local_size_x = 64) in;
layout(buffer_reference, std430, buffer_reference_align = 16) readonly buffer Vectors { vec4 v[]; };
layout(buffer_reference, std430, buffer_reference_align = 4) readonly buffer Floats { float f[]; };
layout(buffer_reference, std430, buffer_reference_align = 4) writeonly buffer Words { uint w[]; };
layout(push_constant, std430) uniform PushBlock { AssignPush pc; };

const uint kMaxQuads = S2D_ASSIGN_MAX_DIMS / 4;

void main() {
    uint i = gl_GlobalInvocationID.x;
    // Lanes past the end still scan (on a feature of zeros) so every lane of a subgroup runs
    // the same loop; only their result is dropped.
    bool live = i < pc.count;
    Vectors features = Vectors(pc.features);
    Vectors centroids = Vectors(pc.centroids);
    Floats norms = Floats(pc.norms);
    uint quads = pc.dims / 4u;
    vec4 x[kMaxQuads];
    [[unroll]] for (uint q = 0u; q < kMaxQuads; ++q) x[q] = live && q < quads ? features.v[i * quads + q] : vec4(0.0);
    float best = 3.0e38;
    uint best_word = 0u;
    // The lanes of a subgroup load one centroid together, lane l its quads l and l + 8 (a
    // contiguous load across lanes), and hand them round by broadcasts, so a word costs two
    // loads a lane instead of sixteen. Needs subgroups of at least 8 lanes (the host checks).
    uint lane = gl_SubgroupInvocationID;
    for (uint c = 0u; c < pc.word_count; ++c) {
        float acc = 0.0;
        uint base = c * quads;
        vec4 low = lane < quads ? centroids.v[base + lane] : vec4(0.0);
        vec4 high = lane + 8u < quads ? centroids.v[base + lane + 8u] : vec4(0.0);
        [[unroll]] for (uint q = 0u; q < kMaxQuads; ++q) {
            vec4 k = q < 8u ? subgroupBroadcast(low, q) : subgroupBroadcast(high, q - 8u);
            if (q < quads) {
                acc = fma(x[q].x, k.x, acc);
                acc = fma(x[q].y, k.y, acc);
                acc = fma(x[q].z, k.z, acc);
                acc = fma(x[q].w, k.w, acc);
            }
        }
        float score = fma(-2.0, acc, norms.f[c]);
        if (score < best) {
            best = score;
            best_word = c;
        }
    }
    if (live) Words(pc.words).w[i] = best_word;
}
