#version 460
#extension GL_GOOGLE_include_directive : require
// Packs the kept keypoints' descriptors without gaps, in the CPU's order (image by image,
// keypoints row-major), so the word assignment scans only real features. Pass 0: one
// invocation per image counts its kept keypoints and numbers them. Pass 1: one invocation
// adds the counts up into each image's first slot, the total, and the assignment's indirect
// dispatch. Both are a few thousand additions, too few to be worth a parallel scan.
#extension GL_EXT_buffer_reference : require
#include "shared/galf_pass_push.h"

layout(local_size_x = 64) in;
layout(buffer_reference, std430, buffer_reference_align = 4) readonly buffer Flags { uint v[]; };
layout(buffer_reference, std430, buffer_reference_align = 4) buffer Uints { uint v[]; };
layout(push_constant, std430) uniform PushBlock { GalfPassPush pc; };

void main() {
    uint id = gl_GlobalInvocationID.x;
    if (pc.pass == 0u) {
        if (id >= pc.images) return;
        uint keypoints = pc.grid * pc.grid, kept = 0u;
        for (uint k = 0u; k < keypoints; ++k) {
            uint at = id * keypoints + k;
            if (Flags(pc.occupied).v[at] != 0u) Uints(pc.ranks).v[at] = kept++;
        }
        Uints(pc.counts).v[id] = kept;
        return;
    }
    if (id != 0u) return;
    uint sum = 0u;
    for (uint i = 0u; i < pc.images; ++i) {
        Uints(pc.bases).v[i] = sum;
        sum += Uints(pc.counts).v[i];
    }
    Uints total = Uints(pc.total);
    total.v[0] = sum;
    total.v[1] = (sum + pc.per_group - 1u) / pc.per_group;  // VkDispatchIndirectCommand
    total.v[2] = 1u;
    total.v[3] = 1u;
}
