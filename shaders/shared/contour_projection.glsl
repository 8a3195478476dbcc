// The orthographic projection every contour shader uses (and engine/contours/contour_cpu.cpp
// mirrors): an object-space point into Vulkan clip space for one view, x right, y down (so
// images come out upright), z in [0,1] with 0 nearest the camera. center_radius: xyz the
// image centre, w the object-space half extent of the image.
vec4 project_view(vec3 p, ContourView view, vec4 center_radius) {
    vec3 q = p - center_radius.xyz;
    float inv_r = 1.0 / center_radius.w;
    return vec4(dot(q, view.right.xyz) * inv_r, -dot(q, view.up.xyz) * inv_r,
                0.5 - 0.5 * dot(q, view.toward_camera.xyz) * inv_r, 1.0);
}
