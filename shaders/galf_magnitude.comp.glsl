#version 460
#extension GL_GOOGLE_include_directive : require
// The response maps: magnitude of the inverse-transformed filtered spectra, normalised.
#extension GL_EXT_buffer_reference : require
#extension GL_EXT_shader_explicit_arithmetic_types_int64 : require
#include "shared/galf_push.h"

layout(local_size_x = 256) in;
layout(buffer_reference, std430, buffer_reference_align = 8) readonly buffer Complexes { vec2 v[]; };
layout(buffer_reference, std430, buffer_reference_align = 4) writeonly buffer FloatsOut { float v[]; };
layout(push_constant, std430) uniform PushBlock { GalfPush pc; };

void main() {
    uint i = gl_GlobalInvocationID.x;
    if (i >= pc.response_size * pc.response_size * pc.orientations * pc.images) return;
    FloatsOut(pc.responses).v[i] = length(Complexes(pc.filtered).v[i]) * pc.scale;
}
