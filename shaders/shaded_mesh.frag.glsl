#version 460
// The face's shaded colour (shaded_mesh.vert).
layout(location = 0) flat in vec3 shaded;
layout(location = 0) out vec4 color;

void main() { color = vec4(clamp(shaded, 0.0, 1.0), 1.0); }
