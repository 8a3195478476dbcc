#version 460
#extension GL_GOOGLE_include_directive : require
// One Zhang-Suen sub-iteration over a batch of images (engine/features/skeleton.h): each
// pixel is decided from `src` alone and written to `dst`; any removal sets the changed flag.
#extension GL_EXT_buffer_reference : require
#include "shared/skeleton_push.h"

layout(local_size_x = 8, local_size_y = 8) in;

layout(buffer_reference, std430, buffer_reference_align = 4) readonly buffer PixelsIn { uint p[]; };
layout(buffer_reference, std430, buffer_reference_align = 4) writeonly buffer PixelsOut { uint p[]; };
layout(buffer_reference, std430, buffer_reference_align = 4) buffer Flags { uint changed; };

layout(push_constant, std430) uniform PushBlock { SkeletonPush pc; };

uint px(PixelsIn src, uint base, int x, int y) {
    if (x < 0 || y < 0 || x >= int(pc.width) || y >= int(pc.height)) return 0u;
    return src.p[base + uint(y) * pc.width + uint(x)] != 0u ? 1u : 0u;
}

void main() {
    int x = int(gl_GlobalInvocationID.x), y = int(gl_GlobalInvocationID.y);
    uint image = gl_GlobalInvocationID.z;
    if (x >= int(pc.width) || y >= int(pc.height) || image >= pc.count) return;
    PixelsIn src = PixelsIn(pc.src);
    PixelsOut dst = PixelsOut(pc.dst);
    uint base = image * pc.width * pc.height;
    uint at = base + uint(y) * pc.width + uint(x);
    uint keep = src.p[at] != 0u ? 1u : 0u;
    if (keep != 0u) {
        uint p[8] = uint[8](px(src, base, x, y - 1), px(src, base, x + 1, y - 1), px(src, base, x + 1, y),
                            px(src, base, x + 1, y + 1), px(src, base, x, y + 1), px(src, base, x - 1, y + 1),
                            px(src, base, x - 1, y), px(src, base, x - 1, y - 1));
        uint b = 0u, a = 0u;
        for (int i = 0; i < 8; ++i) {
            b += p[i];
            a += (p[i] == 0u && p[(i + 1) % 8] == 1u) ? 1u : 0u;
        }
        bool c1 = pc.pass == 0u ? (p[0] * p[2] * p[4]) == 0u : (p[0] * p[2] * p[6]) == 0u;
        bool c2 = pc.pass == 0u ? (p[2] * p[4] * p[6]) == 0u : (p[0] * p[4] * p[6]) == 0u;
        if (b >= 2u && b <= 6u && a == 1u && c1 && c2) {
            keep = 0u;
            Flags(pc.flags).changed = 1u;
        }
    }
    dst.p[at] = keep;
}
