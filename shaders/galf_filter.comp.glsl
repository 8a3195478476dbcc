#version 460
#extension GL_GOOGLE_include_directive : require
// Multiplies each image's spectrum by each orientation's Gabor filter (engine/features/galf.h).
#extension GL_EXT_buffer_reference : require
#extension GL_EXT_shader_explicit_arithmetic_types_int64 : require
#include "shared/galf_push.h"

layout(local_size_x = 256) in;
layout(buffer_reference, std430, buffer_reference_align = 8) readonly buffer Complexes { vec2 v[]; };
layout(buffer_reference, std430, buffer_reference_align = 8) writeonly buffer ComplexesOut { vec2 v[]; };
layout(buffer_reference, std430, buffer_reference_align = 4) readonly buffer Floats { float v[]; };
layout(push_constant, std430) uniform PushBlock { GalfPush pc; };

void main() {
    uint p = gl_GlobalInvocationID.x;
    uint o = gl_GlobalInvocationID.y;
    uint image = gl_GlobalInvocationID.z;
    if (p >= pc.pixels || o >= pc.orientations || image >= pc.images) return;
    vec2 s = Complexes(pc.spectrum).v[image * pc.pixels + p];
    float g = Floats(pc.filters).v[o * pc.pixels + p];
    ComplexesOut(pc.filtered).v[(image * pc.orientations + o) * pc.pixels + p] = s * g;
}
