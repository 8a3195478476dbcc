#version 460
#extension GL_GOOGLE_include_directive : require
// GALF descriptors of one batch's kept keypoints (GalfExtractor::describe): the mean response
// of each orientation in each cell of the patch, L2-normalised, written to the keypoint's slot
// of the packed descriptor array the word assignment reads. One invocation per image and
// keypoint (the grid is (keypoints, slots)). Cell sums come from the summed-area tables galf_integral made, in the CPU's double
// arithmetic and order, so the descriptors are the CPU's (but where a compiler fuses the CPU's
// norm into a multiply-add: then within one float rounding).
#extension GL_EXT_buffer_reference : require
#extension GL_EXT_control_flow_attributes : require
#extension GL_EXT_shader_explicit_arithmetic_types_float64 : require
#include "shared/galf_pass_push.h"

layout(local_size_x = 64) in;
layout(constant_id = 0) const uint kCells = 4;
layout(constant_id = 1) const uint kOrientations = 4;
layout(set = 0, binding = 2) uniform usamplerBuffer tables;
layout(buffer_reference, std430, buffer_reference_align = 4) readonly buffer Ints { int v[]; };
layout(buffer_reference, std430, buffer_reference_align = 4) readonly buffer Flags { uint v[]; };
layout(buffer_reference, std430, buffer_reference_align = 4) writeonly buffer Floats { float v[]; };
layout(buffer_reference, std430, buffer_reference_align = 4) writeonly buffer Uints { uint v[]; };
layout(push_constant, std430) uniform PushBlock { GalfPassPush pc; };

float64_t table_at(int table, int stride, int x, int y) {
    return packDouble2x32(texelFetch(tables, table + y * stride + x).xy);
}

// The sum over [x0, x1) x [y0, y1) of a map, clamped to it, as the CPU's box_sum.
float64_t box_sum(int table, int side, int x0, int y0, int x1, int y1) {
    x0 = clamp(x0, 0, side);
    x1 = clamp(x1, 0, side);
    y0 = clamp(y0, 0, side);
    y1 = clamp(y1, 0, side);
    if (x1 <= x0 || y1 <= y0) return 0.0lf;
    int stride = side + 1;
    precise float64_t sum = table_at(table, stride, x1, y1) - table_at(table, stride, x1, y0) - table_at(table, stride, x0, y1) +
                            table_at(table, stride, x0, y0);
    return sum;
}

void main() {
    uint keypoints = pc.grid * pc.grid;
    uint k = gl_GlobalInvocationID.x, slot = gl_GlobalInvocationID.y;
    if (k >= keypoints) return;
    uint image = pc.first + slot;
    if (image >= pc.images) return;
    uint at = image * keypoints + k;
    if (Flags(pc.occupied).v[at] == 0u) return;
    uint place = Flags(pc.bases).v[image] + Flags(pc.ranks).v[at];
    uint gx = k % pc.grid, gy = k / pc.grid;
    Ints g = Ints(pc.geometry);
    uint cell_lo = 2u * pc.grid, cell_hi = cell_lo + pc.grid * kCells;
    int m = int(pc.response_size);

    float d[kCells * kCells * kOrientations];
    precise float64_t norm2 = 0.0lf;
    [[unroll]] for (uint j = 0u; j < kCells; ++j) {
        int y0 = g.v[cell_lo + gy * kCells + j], y1 = g.v[cell_hi + gy * kCells + j];
        [[unroll]] for (uint i = 0u; i < kCells; ++i) {
            int x0 = g.v[cell_lo + gx * kCells + i], x1 = g.v[cell_hi + gx * kCells + i];
            // Mean over the whole cell area: pixels outside the image count as zero.
            float64_t area = float64_t(max(1, (x1 - x0) * (y1 - y0)));
            [[unroll]] for (uint o = 0u; o < kOrientations; ++o) {
                int table = int((slot * kOrientations + o) * uint(m + 1) * uint(m + 1));
                precise float64_t mean = box_sum(table, m, x0, y0, x1, y1) / area;
                d[(j * kCells + i) * kOrientations + o] = float(mean);
                norm2 += mean * mean;
            }
        }
    }
    // The CPU drops a patch whose responses are all zero; it is marked, and its words dropped.
    bool empty = norm2 <= 0.0lf;
    float inv = empty ? 0.0 : float(1.0lf / sqrt(norm2));
    uint dims = kCells * kCells * kOrientations;
    [[unroll]] for (uint q = 0u; q < dims; ++q) Floats(pc.descriptors).v[place * dims + q] = d[q] * inv;
    Uints(pc.dropped).v[place] = empty ? 1u : 0u;
}
