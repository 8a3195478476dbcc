#version 460
// Outlines over a multisampled shaded picture (shared/outline_edge.h), each sample tested on
// its own, so an outline is as anti-aliased as the faces; blended onto the resolved picture.
#extension GL_GOOGLE_include_directive : require
layout(set = 0, binding = 0) uniform sampler2DMS depth;
float depth_at(ivec2 p, int s) { return texelFetch(depth, p, s).r; }
#include "shared/outline_edge.h"

layout(location = 0) out vec4 color;

void main() {
    float coverage = outline_coverage(ivec2(gl_FragCoord.xy), 4);
    if (coverage == 0.0) discard;
    color = vec4(pc.color_step.rgb, coverage);
}
