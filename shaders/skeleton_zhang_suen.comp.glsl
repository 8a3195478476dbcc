#version 460
#extension GL_GOOGLE_include_directive : require
// One Zhang-Suen sub-iteration (engine/features/skeleton.h) over a batch of bit-packed images:
// each invocation walks down one 32-pixel word column of a strip of rows, keeping the rows
// above, at and below in a sliding window, and decides 32 pixels at once with bitwise logic
// (the neighbour count B and the transition count A are added up bit-sliced). Every pixel is
// decided from the source alone, so the pass is the CPU's pass exactly.
//
// Made for CPU Vulkan (lavapipe) as much as GPUs: a word costs 3 loads (the next row's word and
// its two neighbours), and the loads are texel-buffer fetches (an AVX2 gather on lavapipe,
// where a device-address load is a loop over the lanes).
#extension GL_EXT_buffer_reference : require
#include "shared/skeleton_push.h"

layout(local_size_x = 64) in;
layout(set = 0, binding = 0) uniform usamplerBuffer src;
layout(buffer_reference, std430, buffer_reference_align = 4) writeonly buffer Words { uint w[]; };
layout(buffer_reference, std430, buffer_reference_align = 4) writeonly buffer Flags { uint f[]; };
layout(buffer_reference, std430, buffer_reference_align = 4) readonly buffer Active { uint a[]; };
layout(push_constant, std430) uniform PushBlock { SkeletonPush pc; };

// The word at (x, y) of the image starting at `base`; background outside the image.
uint word_at(int base, int x, int y) {
    bool inside = x >= 0 && y >= 0 && x < int(pc.words_per_row) && y < int(pc.height);
    int cx = clamp(x, 0, int(pc.words_per_row) - 1), cy = clamp(y, 0, int(pc.height) - 1);
    uint v = texelFetch(src, base + cy * int(pc.words_per_row) + cx).x;  // always in range
    return inside ? v : 0u;
}

// Adds one bit plane into the 4-plane count (c0 + 2 c1 + 4 c2 + 8 c3) of each pixel.
void add(uint p, inout uint c0, inout uint c1, inout uint c2, inout uint c3) {
    uint carry = c0 & p;
    c0 ^= p;
    uint carry2 = c1 & carry;
    c1 ^= carry;
    uint carry3 = c2 & carry2;
    c2 ^= carry2;
    c3 |= carry3;
}

// Counts 0 -> 1 transitions: `one` holds pixels with at least one, `more` with two or more.
void transition(uint from, uint to, inout uint one, inout uint more) {
    uint t = ~from & to;
    more |= one & t;
    one |= t;
}

// The three words around x of row y: left, centre, right.
uvec3 row_at(int base, int x, int y) { return uvec3(word_at(base, x - 1, y), word_at(base, x, y), word_at(base, x + 1, y)); }

void main() {
    uint id = gl_GlobalInvocationID.x;
    uint strips = (pc.height + S2D_SKELETON_STRIP_ROWS - 1u) / S2D_SKELETON_STRIP_ROWS;
    uint per_image = pc.words_per_row * strips;
    if (id >= per_image * pc.count) return;
    uint image = id / per_image, within = id % per_image;
    // An image that has stopped changing is the same in both buffers: nothing to do.
    if (Active(pc.live).a[image] == 0u) return;
    int x = int(within % pc.words_per_row), first = int(within / pc.words_per_row * S2D_SKELETON_STRIP_ROWS);
    int last = min(first + int(S2D_SKELETON_STRIP_ROWS), int(pc.height));
    int base = int(image * pc.words_per_row * pc.height);
    uvec3 above = row_at(base, x, first - 1), here = row_at(base, x, first);
    uint removed = 0u;
    for (int y = first; y < last; ++y) {
        uvec3 below = row_at(base, x, y + 1);
        uint c = here.y;
        // The neighbours P2..P9, clockwise from north, as planes aligned with c: the east
        // neighbour of bit b is bit b + 1 (bit 0 of the word to the right for b = 31).
        uint p2 = above.y;
        uint p3 = (above.y >> 1) | (above.z << 31);
        uint p4 = (c >> 1) | (here.z << 31);
        uint p5 = (below.y >> 1) | (below.z << 31);
        uint p6 = below.y;
        uint p7 = (below.y << 1) | (below.x >> 31);
        uint p8 = (c << 1) | (here.x >> 31);
        uint p9 = (above.y << 1) | (above.x >> 31);
        uint c0 = 0u, c1 = 0u, c2 = 0u, c3 = 0u;
        add(p2, c0, c1, c2, c3);
        add(p3, c0, c1, c2, c3);
        add(p4, c0, c1, c2, c3);
        add(p5, c0, c1, c2, c3);
        add(p6, c0, c1, c2, c3);
        add(p7, c0, c1, c2, c3);
        add(p8, c0, c1, c2, c3);
        add(p9, c0, c1, c2, c3);
        uint b_in_range = (c1 | c2 | c3) & ~(c3 | (c0 & c1 & c2));  // 2 <= B <= 6
        uint one = 0u, more = 0u;
        transition(p2, p3, one, more);
        transition(p3, p4, one, more);
        transition(p4, p5, one, more);
        transition(p5, p6, one, more);
        transition(p6, p7, one, more);
        transition(p7, p8, one, more);
        transition(p8, p9, one, more);
        transition(p9, p2, one, more);
        uint a_is_one = one & ~more;
        uint products = pc.pass == 0u ? ~(p2 & p4 & p6) & ~(p4 & p6 & p8) : ~(p2 & p4 & p8) & ~(p2 & p6 & p8);
        uint remove = c & b_in_range & a_is_one & products;
        removed |= remove;
        Words(pc.dst).w[base + y * int(pc.words_per_row) + x] = c & ~remove;
        above = here;
        here = below;
    }
    if (removed != 0u) Flags(pc.flags).f[pc.iteration * pc.count + image] = 1u;
}
