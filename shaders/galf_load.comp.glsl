#version 460
#extension GL_GOOGLE_include_directive : require
// The transform's input for one GALF batch: each thinned image's pixels (1 on a line, else
// 0) as complex values; slots past the run's last image are zero. One invocation per two
// pixels (one vec4 store: on lavapipe a store through a device address is a loop over the
// lanes, so fewer and wider stores are what count).
#extension GL_EXT_buffer_reference : require
#include "shared/galf_pass_push.h"

layout(local_size_x = 64) in;
layout(set = 0, binding = 0) uniform usamplerBuffer thinned;
layout(buffer_reference, std430, buffer_reference_align = 16) writeonly buffer Pairs { vec4 v[]; };
layout(push_constant, std430) uniform PushBlock { GalfPassPush pc; };

void main() {
    uint pairs = pc.size * pc.size / 2u;  // the size is even (FeaturePassGpu checks)
    uint id = gl_GlobalInvocationID.x;
    if (id >= pairs * pc.batch) return;
    uint slot = id / pairs, pixel = (id % pairs) * 2u;
    uint y = pixel / pc.size, x = pixel % pc.size;
    uint image = pc.first + slot;
    uint word = image < pc.images ? texelFetch(thinned, int((image * pc.size + y) * pc.words_per_row + x / 32u)).x : 0u;
    uint bits = word >> (x % 32u);
    Pairs(pc.spectrum).v[id] = vec4(float(bits & 1u), 0.0, float((bits >> 1u) & 1u), 0.0);
}
