#version 460
// The outline pass of engine/render/shaded_gpu: one triangle over the whole target (the
// scissor keeps it to one picture's tile).
void main() {
    vec2 p = vec2((gl_VertexIndex << 1) & 2, gl_VertexIndex & 2);
    gl_Position = vec4(p * 2.0 - 1.0, 0.0, 1.0);
}
