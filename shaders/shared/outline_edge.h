// The outline test of shaders/shaded_outline{,_ms}.frag.glsl (GLSL only), the rule of
// render/shaded_cpu's outlines: a sample of the object is on an outline when the same sample of
// a pixel beside it along x or y is background (depth 1, the clear value) or more than
// pc.color_step.w apart in depth. The includer defines depth_at(ivec2 pixel, int sample).
#ifndef S2D_SHADERS_SHARED_OUTLINE_EDGE_H
#define S2D_SHADERS_SHARED_OUTLINE_EDGE_H

layout(push_constant, std430) uniform OutlinePush {
    vec4 color_step;   // rgb: the outline's colour; w: the depth step that makes an edge
    ivec4 tile;        // xy: the tile's first pixel, zw: one past its last
} pc;

// The share of the pixel's `samples` samples on an outline.
float outline_coverage(ivec2 p, int samples) {
    int on = 0;
    for (int s = 0; s < samples; ++s) {
        float c = depth_at(p, s);
        if (c >= 1.0) continue;
        bool edge = false;
        const ivec2 steps[4] = ivec2[4](ivec2(1, 0), ivec2(-1, 0), ivec2(0, 1), ivec2(0, -1));
        for (int k = 0; k < 4; ++k) {
            ivec2 q = p + steps[k];
            // Beyond the tile is background, as beyond the CPU reference's image.
            float n = any(lessThan(q, pc.tile.xy)) || any(greaterThanEqual(q, pc.tile.zw)) ? 1.0 : depth_at(q, s);
            edge = edge || n >= 1.0 || abs(n - c) > pc.color_step.w;
        }
        on += edge ? 1 : 0;
    }
    return float(on) / float(samples);
}

#endif
