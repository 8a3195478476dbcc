#version 460
// The shaded design picture (engine/render/shaded_gpu): orthographic, the joint framing of
// render::render_shaded_framed, Lambert light from the viewer's upper left on each face's own
// normal (two-sided: open parts show their inside too), colour by the part's label.
#extension GL_GOOGLE_include_directive : require
#include "shared/shaded_push.h"

layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;

layout(location = 0) flat out vec3 shaded;

void main() {
    vec3 q = position - pc.centre_radius.xyz;
    float r = pc.centre_radius.w;
    // Image x along `right`, y down along -`up`; nearer the camera is smaller depth.
    gl_Position = vec4(dot(q, pc.right.xyz) / r, -dot(q, pc.up.xyz) / r, 0.5 - 0.25 * dot(q, pc.toward.xyz) / r, 1.0);
    shaded = pc.color.rgb * (0.35 + 0.65 * abs(dot(normal, pc.light.xyz)));
}
