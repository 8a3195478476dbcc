#version 460
#extension GL_GOOGLE_include_directive : require
// The nearest visual word of each feature by brute force (engine/index/vocabulary.h):
// squared Euclidean distance, lowest index on ties.
#extension GL_EXT_buffer_reference : require
#extension GL_EXT_shader_explicit_arithmetic_types_int64 : require
#include "shared/assign_push.h"

layout(local_size_x = 64) in;
layout(buffer_reference, std430, buffer_reference_align = 16) readonly buffer Vectors { vec4 v[]; };
layout(buffer_reference, std430, buffer_reference_align = 4) writeonly buffer Words { uint w[]; };
layout(push_constant, std430) uniform PushBlock { AssignPush pc; };

void main() {
    uint i = gl_GlobalInvocationID.x;
    if (i >= pc.count) return;
    Vectors features = Vectors(pc.features);
    Vectors centroids = Vectors(pc.centroids);
    uint quads = pc.dims / 4u;
    float best = 3.0e38;
    uint best_word = 0u;
    for (uint c = 0u; c < pc.word_count; ++c) {
        float d = 0.0;
        for (uint q = 0u; q < quads; ++q) {
            vec4 e = features.v[i * quads + q] - centroids.v[c * quads + q];
            d += dot(e, e);
        }
        if (d < best) {
            best = d;
            best_word = c;
        }
    }
    Words(pc.words).w[i] = best_word;
}
