#version 450
// The studio's pictures (canvas, design, thumbnails) drawn inside Dear ImGui's draw lists:
// ImGui's vertex layout and transform, the picture's own texture (ImGui 1.86's Vulkan backend
// binds only its font texture, so these draws switch to this pipeline for their quads).
layout(location = 0) in vec2 in_position;
layout(location = 1) in vec2 in_uv;
layout(location = 2) in vec4 in_color;
layout(push_constant) uniform Transform {
    vec2 scale;
    vec2 translate;
} transform;
layout(location = 0) out vec2 uv;
layout(location = 1) out vec4 color;

void main() {
    uv = in_uv;
    color = in_color;
    gl_Position = vec4(in_position * transform.scale + transform.translate, 0.0, 1.0);
}
