#version 460
#extension GL_GOOGLE_include_directive : require
// Depth of the mesh into every layer of the view array: one instance per view.
#extension GL_ARB_shader_viewport_layer_array : require
#include "shared/contour_refs.glsl"

void main() {
    ContourView view = pc.views.v[gl_InstanceIndex];
    gl_Position = to_atlas(project_to_clip(pc.vertices.v[gl_VertexIndex].position_k1.xyz, view), gl_InstanceIndex);
    gl_Layer = output_layer(gl_InstanceIndex);
}
