#version 460
// Outlines over a single-sampled shaded picture (shared/outline_edge.h), blended on.
#extension GL_GOOGLE_include_directive : require
layout(set = 0, binding = 0) uniform sampler2D depth;
float depth_at(ivec2 p, int s) { return texelFetch(depth, p, 0).r; }
#include "shared/outline_edge.h"

layout(location = 0) out vec4 color;

void main() {
    float coverage = outline_coverage(ivec2(gl_FragCoord.xy), 1);
    if (coverage == 0.0) discard;
    color = vec4(pc.color_step.rgb, coverage);
}
