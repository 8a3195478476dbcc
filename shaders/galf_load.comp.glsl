#version 460
#extension GL_GOOGLE_include_directive : require
// The transform's input for one GALF batch: each thinned image's pixels (1 on a line, else
// 0) as complex values; slots past the run's last image are zero. One invocation per two
// pixels (one vec4 store: on lavapipe a store through a device address is a loop over the
// lanes, so fewer and wider stores are what count); the grid is (pixel pairs of a row, rows,
// slots), because lavapipe does an integer division by a value it cannot see one lane at a time.
#extension GL_EXT_buffer_reference : require
#include "shared/galf_pass_push.h"

layout(local_size_x = 32) in;
layout(set = 0, binding = 0) uniform usamplerBuffer thinned;
layout(buffer_reference, std430, buffer_reference_align = 16) writeonly buffer Pairs { vec4 v[]; };
layout(push_constant, std430) uniform PushBlock { GalfPassPush pc; };

void main() {
    uint x = gl_GlobalInvocationID.x * 2u, y = gl_GlobalInvocationID.y, slot = gl_GlobalInvocationID.z;
    if (x >= pc.size) return;  // the size is even (FeaturePassGpu checks)
    uint image = pc.first + slot;
    uint word = image < pc.images ? texelFetch(thinned, int((image * pc.size + y) * pc.words_per_row + x / 32u)).x : 0u;
    uint bits = word >> (x % 32u);
    Pairs(pc.spectrum).v[((slot * pc.size + y) * pc.size + x) / 2u] = vec4(float(bits & 1u), 0.0, float((bits >> 1u) & 1u), 0.0);
}
