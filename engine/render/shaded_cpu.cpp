#include "engine/render/shaded_cpu.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

namespace s2d::render {

glm::vec3 label_color(const std::string& label) {
    static const glm::vec3 palette[] = {{0.90f, 0.45f, 0.35f}, {0.35f, 0.60f, 0.90f}, {0.45f, 0.75f, 0.40f},
                                        {0.95f, 0.75f, 0.30f}, {0.65f, 0.45f, 0.85f}, {0.30f, 0.75f, 0.75f},
                                        {0.85f, 0.50f, 0.70f}, {0.60f, 0.60f, 0.60f}};
    // The project's labels, chosen so that no two labels of one class share a colour; any
    // other name falls back to a hash.
    static const std::pair<const char*, int> known[] = {
        {"seat", 0},          {"back", 1},    {"legs", 2},
        {"armrest", 3},       {"top", 4},  // chair, table
        {"fuselage", 7},      {"wings", 6},   {"horizontal_tail", 5},
        {"vertical_tail", 0}, {"engines", 1},               // airplane
        {"body", 5},          {"head", 3},    {"tail", 4},  // bird (+ wings, legs)
        {"neck", 6},          {"handle", 3},  {"base", 0},
        {"spout", 1},                        // vase (+ body)
        {"shade", 3},         {"pole", 7}};  // lamp (+ base)
    for (const auto& [name, index] : known)
        if (label == name) return palette[index];
    uint32_t h = 2166136261u;
    for (char c : label) h = (h ^ uint8_t(c)) * 16777619u;
    return palette[h % (sizeof(palette) / sizeof(palette[0]))];
}

namespace {

// Darkens each object pixel whose neighbour `reach` pixels away along x or y (or the image's
// edge) is background, or whose depth differs from that neighbour's by more than `step`.
void draw_outlines(image::Image8& out, const std::vector<float>& depth, float step, int reach) {
    const int w = out.width, h = out.height;
    constexpr float kNone = std::numeric_limits<float>::max();
    const uint8_t ink[3] = {uint8_t(kOutlineColor.r * 255.0f + 0.5f), uint8_t(kOutlineColor.g * 255.0f + 0.5f),
                            uint8_t(kOutlineColor.b * 255.0f + 0.5f)};
    std::vector<uint8_t> edge(size_t(w) * size_t(h), 0);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const float c = depth[size_t(y) * size_t(w) + size_t(x)];
            if (c == kNone) continue;
            for (auto [dx, dy] : {std::pair{reach, 0}, {-reach, 0}, {0, reach}, {0, -reach}}) {
                const int nx = x + dx, ny = y + dy;
                const float n =
                    nx < 0 || ny < 0 || nx >= w || ny >= h ? kNone : depth[size_t(ny) * size_t(w) + size_t(nx)];
                if (n == kNone || std::abs(n - c) > step) edge[size_t(y) * size_t(w) + size_t(x)] = 1;
            }
        }
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            if (edge[size_t(y) * size_t(w) + size_t(x)]) std::memcpy(out.at(x, y), ink, 3);
}

// render_shaded_framed with outlines `outline_reach` pixels wide (0: none).
image::Image8 render_with_outlines(const std::vector<ColoredMesh>& meshes, const contours::ViewFrame& view, int size,
                                   glm::vec3 centre, float radius, int outline_reach) {
    image::Image8 out(size, size, 3, 255);
    std::vector<float> depth(size_t(size) * size, std::numeric_limits<float>::max());
    const glm::vec3 light = glm::normalize(view.toward_camera + 0.5f * view.up - 0.4f * view.right);
    auto screen = [&](glm::vec3 p) {
        glm::vec3 q = p - centre;
        float half = 0.5f * float(size);
        return glm::vec3((glm::dot(q, view.right) / radius + 1.0f) * half,
                         (-glm::dot(q, view.up) / radius + 1.0f) * half, -glm::dot(q, view.toward_camera));
    };
    for (const ColoredMesh& cm : meshes) {
        const geometry::Mesh& m = *cm.mesh;
        for (const glm::uvec3& f : m.faces) {
            glm::vec3 pa = m.positions[f.x], pb = m.positions[f.y], pc = m.positions[f.z];
            glm::vec3 n = glm::cross(pb - pa, pc - pa);
            float len = glm::length(n);
            if (len <= 0.0f) continue;
            n /= len;
            // Two-sided: open parts show their inside too.
            float lambert = std::abs(glm::dot(n, light));
            glm::vec3 color = cm.color * (0.35f + 0.65f * lambert);
            glm::vec3 a = screen(pa), b = screen(pb), c = screen(pc);
            float area = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
            if (area == 0.0f) continue;
            int x0 = std::max(0, int(std::floor(std::min({a.x, b.x, c.x})))),
                x1 = std::min(size - 1, int(std::ceil(std::max({a.x, b.x, c.x}))));
            int y0 = std::max(0, int(std::floor(std::min({a.y, b.y, c.y})))),
                y1 = std::min(size - 1, int(std::ceil(std::max({a.y, b.y, c.y}))));
            for (int y = y0; y <= y1; ++y)
                for (int x = x0; x <= x1; ++x) {
                    float px = float(x) + 0.5f, py = float(y) + 0.5f;
                    float w0 = ((b.x - px) * (c.y - py) - (b.y - py) * (c.x - px)) / area;
                    float w1 = ((c.x - px) * (a.y - py) - (c.y - py) * (a.x - px)) / area;
                    float w2 = 1.0f - w0 - w1;
                    if (w0 < 0.0f || w1 < 0.0f || w2 < 0.0f) continue;
                    float z = w0 * a.z + w1 * b.z + w2 * c.z;
                    float& d = depth[size_t(y) * size + x];
                    if (z >= d) continue;
                    d = z;
                    uint8_t* px8 = out.at(x, y);
                    for (int k = 0; k < 3; ++k) px8[k] = uint8_t(std::clamp(color[k], 0.0f, 1.0f) * 255.0f);
                }
        }
    }
    if (outline_reach > 0) draw_outlines(out, depth, kOutlineDepthStep * radius, outline_reach);
    return out;
}

}  // namespace

image::Image8 render_shaded(const std::vector<ColoredMesh>& meshes, const contours::ViewFrame& view, int size) {
    glm::vec3 lo(std::numeric_limits<float>::max()), hi(-std::numeric_limits<float>::max());
    for (const ColoredMesh& m : meshes)
        for (const glm::vec3& p : m.mesh->positions) {
            lo = glm::min(lo, p);
            hi = glm::max(hi, p);
        }
    if (lo.x > hi.x) return image::Image8(size, size, 3, 255);
    return render_shaded_framed(meshes, view, size, 0.5f * (lo + hi), 0.5f * glm::length(hi - lo) * 1.05f);
}

image::Image8 render_shaded_framed(const std::vector<ColoredMesh>& meshes, const contours::ViewFrame& view, int size,
                                   glm::vec3 centre, float radius, bool outlines) {
    return render_with_outlines(meshes, view, size, centre, radius, outlines ? 1 : 0);
}

}  // namespace s2d::render

namespace s2d::render {

image::Image8 render_shaded_framed_antialiased(const std::vector<ColoredMesh>& meshes, const contours::ViewFrame& view,
                                               int size, glm::vec3 centre, float radius, bool outlines) {
    // The outlines two pixels wide at twice the size: one pixel, anti-aliased, at the size asked for.
    const image::Image8 big = render_with_outlines(meshes, view, 2 * size, centre, radius, outlines ? 2 : 0);
    image::Image8 out(size, size, 3);
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x)
            for (int c = 0; c < 3; ++c) {
                const int sum = big.at(2 * x, 2 * y)[c] + big.at(2 * x + 1, 2 * y)[c] + big.at(2 * x, 2 * y + 1)[c] +
                                big.at(2 * x + 1, 2 * y + 1)[c];
                out.at(x, y)[c] = uint8_t((sum + 2) / 4);
            }
    return out;
}

}  // namespace s2d::render
