#version 460
#extension GL_GOOGLE_include_directive : require
// Turns the append counter of the segment pass into indirect draw arguments: six vertices
// (two triangles) per stored segment.
#include "shared/contour_refs.glsl"

layout(local_size_x = 1) in;

void main() {
    uint stored = min(pc.counters.c.segments_emitted, pc.counters.c.capacity);
    pc.counters.c.vertex_count = 6u * stored;
    pc.counters.c.instance_count = 1u;
    pc.counters.c.first_vertex = 0u;
    pc.counters.c.first_instance = 0u;
}
