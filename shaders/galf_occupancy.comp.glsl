#version 460
#extension GL_GOOGLE_include_directive : require
// Which GALF keypoints keep a descriptor: those whose patch holds a line pixel of the thinned
// image (GalfExtractor::describe's first test), one invocation per image and keypoint, on the
// bit-packed rows the thinning left on the device. The grid is (keypoints, images): lavapipe
// does an integer division by a value it cannot see one lane at a time.
#extension GL_EXT_buffer_reference : require
#include "shared/galf_pass_push.h"

layout(local_size_x = 64) in;
layout(set = 0, binding = 0) uniform usamplerBuffer thinned;
layout(buffer_reference, std430, buffer_reference_align = 4) readonly buffer Ints { int v[]; };
layout(buffer_reference, std430, buffer_reference_align = 4) writeonly buffer Uints { uint v[]; };
layout(push_constant, std430) uniform PushBlock { GalfPassPush pc; };

// Bits lo..hi-1 of a word (0 <= lo < hi <= 32).
uint bit_range(int lo, int hi) {
    uint upper = hi >= 32 ? 0xffffffffu : (1u << uint(hi)) - 1u;
    return upper & ~((1u << uint(lo)) - 1u);
}

void main() {
    uint keypoints = pc.grid * pc.grid;
    uint k = gl_GlobalInvocationID.x, image = gl_GlobalInvocationID.y;
    if (k >= keypoints) return;
    uint id = image * keypoints + k;
    uint gx = k % pc.grid, gy = k / pc.grid;
    Ints g = Ints(pc.geometry);
    int n = int(pc.size);
    int x0 = clamp(g.v[gx], 0, n), x1 = clamp(g.v[pc.grid + gx], 0, n);
    int y0 = clamp(g.v[gy], 0, n), y1 = clamp(g.v[pc.grid + gy], 0, n);
    int base = int(image * pc.size * pc.words_per_row);
    bool line = false;
    for (int y = y0; y < y1 && !line; ++y)
        for (int w = x0 / 32; w * 32 < x1 && !line; ++w) {
            uint bits = texelFetch(thinned, base + y * int(pc.words_per_row) + w).x;
            line = (bits & bit_range(max(x0 - w * 32, 0), min(x1 - w * 32, 32))) != 0u;
        }
    Uints(pc.occupied).v[id] = line ? 1u : 0u;
}
