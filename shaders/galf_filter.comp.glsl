#version 460
#extension GL_GOOGLE_include_directive : require
// Multiplies the central m x m frequencies of each image's n x n spectrum by each
// orientation's Gabor filter (engine/features/galf.h), in the layout of an m x m transform.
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
    uint m = pc.response_size, n = pc.size;
    if (p >= m * m || o >= pc.orientations || image >= pc.images) return;
    int kx = int(p % m), ky = int(p / m);
    int fx = kx < int(m / 2u) ? kx : kx - int(m);
    int fy = ky < int(m / 2u) ? ky : ky - int(m);
    uint source = uint((fy + int(n)) % int(n)) * n + uint((fx + int(n)) % int(n));
    vec2 s = Complexes(pc.spectrum).v[image * n * n + source];
    float g = Floats(pc.filters).v[o * m * m + p];
    ComplexesOut(pc.filtered).v[(image * pc.orientations + o) * m * m + p] = s * g;
}
