#version 460
#extension GL_GOOGLE_include_directive : require
// Summed-area tables of one GALF batch's response maps, in double and in the CPU's order of
// additions (GalfExtractor::describe: a running sum along each row, added to the table's
// value one row up), so the tables are the CPU's bit for bit. Pass 0: one invocation per row
// of a map writes the row's running sums; pass 1: one invocation per column adds them down.
// Row 0 and column 0 stay zero (the buffer is cleared when made and never written there).
// The grid is (lines, maps).
#extension GL_EXT_buffer_reference : require
#extension GL_EXT_shader_explicit_arithmetic_types_float64 : require
#include "shared/galf_pass_push.h"

layout(local_size_x = 64) in;
layout(set = 0, binding = 1) uniform samplerBuffer responses;
layout(buffer_reference, std430, buffer_reference_align = 8) buffer Doubles { float64_t v[]; };
layout(push_constant, std430) uniform PushBlock { GalfPassPush pc; };

void main() {
    uint m = pc.response_size, stride = m + 1u;
    uint line = gl_GlobalInvocationID.x, map = gl_GlobalInvocationID.y;
    if (line >= m) return;
    Doubles t = Doubles(pc.tables);
    uint table = map * stride * stride;
    if (pc.pass == 0u) {
        precise float64_t row = 0.0lf;
        for (uint x = 0u; x < m; ++x) {
            row += float64_t(texelFetch(responses, int(map * m * m + line * m + x)).x);
            t.v[table + (line + 1u) * stride + x + 1u] = row;
        }
    } else {
        precise float64_t above = 0.0lf;
        for (uint y = 0u; y < m; ++y) {
            uint at = table + (y + 1u) * stride + line + 1u;
            above = above + t.v[at];
            t.v[at] = above;
        }
    }
}
