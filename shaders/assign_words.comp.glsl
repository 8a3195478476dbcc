#version 460
#extension GL_GOOGLE_include_directive : require
// The nearest visual word of each feature (engine/index/vocabulary.h), computed exactly as
// the CPU's AVX2 kernel does so the words are identical: score = |c|^2 - 2 x.c with x.c
// accumulated by fused multiply-adds in dimension order and the score itself one fused
// multiply-add; the lowest index wins a tie.
//
// Made for CPU Vulkan (lavapipe) as much as GPUs: each invocation keeps its features in
// registers (read from a texel buffer: a vector load per lane on lavapipe, where a device
// address load is a loop over the lanes), and every lane reads the same centroid at the same
// time from a uniform buffer.
// Lavapipe (Mesa 22.3) makes such a load one scalar load and a broadcast only when it can see
// the offset is uniform, which it sees for constants and push constants but not for a loop
// counter; otherwise (and for every load through a device address) it loops over the lanes.
// So a dispatch scans a fixed group of words, unrolled: every centroid offset is a push
// constant plus a constant. The feature's size is a specialization constant, so the loops
// unroll with no per-lane masks.
#extension GL_EXT_buffer_reference : require
#extension GL_EXT_shader_explicit_arithmetic_types_int64 : require
#extension GL_EXT_control_flow_attributes : require
#include "shared/assign_push.h"

layout(local_size_x = 64) in;
layout(constant_id = 0) const uint kQuads = 16;         // feature dimensions / 4
layout(constant_id = 1) const uint kChunkQuads = 4096;  // the centroid buffer's vec4s
layout(constant_id = 2) const uint kChunkNorms = 1024;  // the norm buffer's vec4s
layout(constant_id = 3) const uint kPerLane = 2;        // features per invocation

layout(set = 0, binding = 0, std140) uniform Centroids { vec4 centroids[kChunkQuads]; };
layout(set = 0, binding = 1, std140) uniform Norms { vec4 norms[kChunkNorms]; };
layout(set = 1, binding = 0) uniform samplerBuffer features;
layout(buffer_reference, std430, buffer_reference_align = 4) buffer Floats { float f[]; };
layout(buffer_reference, std430, buffer_reference_align = 4) buffer Words { uint w[]; };
layout(buffer_reference, std430, buffer_reference_align = 4) readonly buffer Count { uint n; };
layout(push_constant, std430) uniform PushBlock { AssignPush pc; };

void main() {
    // Each invocation takes kPerLane consecutive features, so every centroid value it loads
    // (a scalar load and a bounds check on lavapipe) feeds kPerLane multiply-adds.
    uint first = gl_GlobalInvocationID.x * kPerLane;
    uint count = pc.count_ref != 0ul ? min(Count(pc.count_ref).n, pc.count) : pc.count;
    if (first >= count) return;  // a whole invocation past the end (an indirect dispatch's last group)
    vec4 x[kPerLane][kQuads];
    float best[kPerLane];
    uint best_word[kPerLane];
    [[unroll]] for (uint f = 0u; f < kPerLane; ++f) {
        // Lanes past the end scan too (a feature of zeros), so the code stays uniform; only
        // their result is dropped.
        uint i = first + f;
        bool live = i < count;
        uint safe = live ? i : 0u;
        [[unroll]] for (uint q = 0u; q < kQuads; ++q) {
            vec4 texel = texelFetch(features, int(safe * kQuads + q));  // always in range
            x[f][q] = live ? texel : vec4(0.0);
        }
        best[f] = 3.0e38;
        best_word[f] = 0u;
        if (pc.first_word > 0u && live) {
            best[f] = Floats(pc.scores).f[i];
            best_word[f] = Words(pc.words).w[i];
        }
    }
    [[unroll]] for (uint c = 0u; c < S2D_ASSIGN_GROUP_WORDS; ++c) {
        float acc[kPerLane];
        [[unroll]] for (uint f = 0u; f < kPerLane; ++f) acc[f] = 0.0;
        uint word = pc.chunk_word + c;
        uint base = word * kQuads;
        [[unroll]] for (uint q = 0u; q < kQuads; ++q) {
            vec4 k = centroids[base + q];
            [[unroll]] for (uint f = 0u; f < kPerLane; ++f) {
                acc[f] = fma(x[f][q].x, k.x, acc[f]);
                acc[f] = fma(x[f][q].y, k.y, acc[f]);
                acc[f] = fma(x[f][q].z, k.z, acc[f]);
                acc[f] = fma(x[f][q].w, k.w, acc[f]);
            }
        }
        // Padding words past the vocabulary's end have a norm of +infinity and never win.
        float norm = norms[word >> 2u][word & 3u];
        [[unroll]] for (uint f = 0u; f < kPerLane; ++f) {
            float score = fma(-2.0, acc[f], norm);
            if (score < best[f]) {
                best[f] = score;
                best_word[f] = pc.first_word + c;
            }
        }
    }
    [[unroll]] for (uint f = 0u; f < kPerLane; ++f) {
        uint i = first + f;
        if (i < count) {
            Words(pc.words).w[i] = best_word[f];
            Floats(pc.scores).f[i] = best[f];
        }
    }
}
