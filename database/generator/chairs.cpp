// Chairs. Families from furniture typology (dimensions from Neufert, Architects' Data, and
// Panero & Zelnik, Human Dimension and Interior Space; office chairs from ANSI/BIFMA X5.1):
//   windsor      saddle seat, splayed turned legs with an H-stretcher, bow back of spindles
//   ladder-back  turned posts and legs with rungs, curved horizontal slats, a thick rush seat
//   dining       square tapered legs with an apron, a splat back between posts, a panel seat
//   office       five-star base on a gas column with casters, padded seat and back, T arms
//   cantilever   one bent steel tube for the base (Stam, Breuer), sling seat, tube back
//   club         upholstered box seat on bun feet, thick back and roll arms
//   stool        round seat on splayed legs with a ring stretcher, no back
// Seat height 0.43-0.48 m (stools 0.45-0.76), seat 0.40-0.50 m wide and deep, back 0.35-0.55 m
// above the seat, arms 0.20-0.25 m above it.
#include <cmath>
#include <map>
#include <numbers>

#include "database/generator/classes.h"
#include "database/generator/shapes.h"

namespace s2d::database::shapes {
namespace {

struct ChairFrame {
    float w, dp;     // seat width (x) and depth (z)
    float h, t;      // seat bottom height and thickness
    float top;       // seat top (h + t)
    float rear;      // z of the seat's rear edge
    float bh, tilt;  // back height above the seat, lean back (z per y)
    float splay;     // how far legs reach out at the floor
    float a, b, e;   // the seat's outline: |x/a|^e + |z/b|^e = 1 (a large e: nearly a rectangle)
    // Half the seat's width at depth z, less `inset`: where posts and supports can stand on it.
    float half_width(float z, float inset) const {
        float u = std::min(1.0f, std::abs(z) / b);
        return a * std::pow(std::max(0.0f, 1.0f - std::pow(u, e)), 1.0f / e) - inset;
    }
    vec3 lean(vec3 p) const { return {p.x, p.y, p.z - tilt * (p.y - top)}; }
};

// Radius profiles of turnings, t = 0 at the foot.
float windsor_leg(float t) {
    return 0.62f + 0.38f * t + 0.35f * bump(t, 0.62f, 0.12f) - 0.18f * bump(t, 0.42f, 0.04f) +
           0.2f * bump(t, 0.4f, 0.03f);
}
float ladder_post(float t) { return 0.85f + 0.15f * bump(t, 0.97f, 0.04f) - 0.1f * bump(t, 0.93f, 0.015f); }
float spindle(float t) { return 0.7f + 0.3f * bump(t, 0.3f, 0.25f); }
float rung(float t) { return 0.75f + 0.25f * bump(t, 0.5f, 0.3f); }

Mesh seat_mesh(const std::string& v, const ChairFrame& f) {
    using namespace geometry;
    if (v == "saddle") {
        Mesh m = make_slab(superellipse_section(0.5f * f.w, 0.5f * f.dp, 2.6f, 48), f.h, f.top, 0.35f * f.t, 3, 6);
        // Two hollows, one under each thigh, and a raised pommel between them at the front.
        displace(m, [&](vec3 p) {
            if (p.y < f.h + 0.6f * f.t) return vec3(0.0f);
            float s = 0.22f * f.w;
            float hollow =
                std::exp(-((p.x - 0.2f * f.w) * (p.x - 0.2f * f.w) + (p.z + 0.05f * f.dp) * (p.z + 0.05f * f.dp)) /
                         (s * s)) +
                std::exp(-((p.x + 0.2f * f.w) * (p.x + 0.2f * f.w) + (p.z + 0.05f * f.dp) * (p.z + 0.05f * f.dp)) /
                         (s * s));
            return vec3(0.0f, -0.45f * f.t * hollow, 0.0f);
        });
        return m;
    }
    if (v == "rush")
        return make_rounded_box({-0.5f * f.w, f.h, -0.5f * f.dp}, {0.5f * f.w, f.top, 0.5f * f.dp}, 0.4f * f.t, 3);
    if (v == "padded" || v == "upholstered") {
        float e = v == "padded" ? 3.0f : 4.5f;
        Mesh m = make_slab(superellipse_section(0.5f * f.w, 0.5f * f.dp, e, 56), f.h, f.top, 0.45f * f.t, 4, 6);
        // A crowned top, and for a padded office seat a waterfall front edge.
        displace(m, [&](vec3 p) {
            if (p.y < f.top - 0.5f * f.t) return vec3(0.0f);
            float u = 2.0f * p.x / f.w, w = 2.0f * p.z / f.dp;
            float crown = 0.18f * f.t * std::max(0.0f, 1.0f - u * u) * std::max(0.0f, 1.0f - w * w);
            float fall = v == "padded" && w > 0.5f ? -0.5f * f.t * (w - 0.5f) * (w - 0.5f) * 4.0f : 0.0f;
            return vec3(0.0f, crown + fall, 0.0f);
        });
        return m;
    }
    if (v == "sling") {
        Mesh m = make_slab(rounded_rect_section(0.5f * f.w, 0.5f * f.dp, 0.06f, 5), f.h, f.top, 0.4f * f.t, 2, 5);
        displace(m, [&](vec3 p) {
            float u = 2.0f * p.z / f.dp;
            return vec3(0.0f, -0.012f * (1.0f - u * u), 0.0f);
        });
        return m;
    }
    if (v == "round") {
        float r = 0.5f * std::min(f.w, f.dp);
        return make_slab(circle_section(r, 48), f.h, f.top, 0.35f * f.t, 3, 5);
    }
    // "panel": a wooden seat, wider at the front, its edges rounded.
    Mesh m = make_slab(rounded_rect_section(0.5f * f.w, 0.5f * f.dp, 0.04f, 5), f.h, f.top, 0.3f * f.t, 3, 4);
    displace(m, [&](vec3 p) { return vec3(0.06f * p.x * (p.z / f.dp), 0.0f, 0.0f); });
    return m;
}

Mesh back_mesh(const std::string& v, const ChairFrame& f, Dice& d) {
    using namespace geometry;
    const float base = f.top - 0.4f * f.t, z = -f.b + 0.045f;
    const float half = f.half_width(z, 0.025f);
    if (v == "spindle") {
        // A bow: an arch from the seat's rear corners, spindles up into it, all bent round the
        // sitter in plan.
        std::vector<vec3> bow;
        for (int i = 0; i <= 40; ++i) {
            float a = kPi * float(i) / 40.0f;
            float x = half * std::cos(a), y = base + (f.bh + 0.4f * f.t) * std::pow(std::max(0.0f, std::sin(a)), 0.7f);
            bow.push_back(f.lean({x, y, z - 0.06f * (1.0f - (x / half) * (x / half))}));
        }
        std::vector<Mesh> parts{tube(bow, 0.016f, 12)};
        int n = 5 + 2 * d.pick(3);
        for (int i = 1; i <= n; ++i) {
            float x = half * (-1.0f + 2.0f * float(i) / float(n + 1));
            float y =
                base + (f.bh + 0.4f * f.t) * std::pow(std::sqrt(std::max(0.0f, 1.0f - (x / half) * (x / half))), 0.7f);
            vec3 zc(0.0f, 0.0f, -0.06f * (1.0f - (x / half) * (x / half)));
            parts.push_back(
                turned_between(f.lean(vec3(x, base, z) + zc), f.lean(vec3(x, y, z) + zc), 0.009f, spindle, 12, 10));
        }
        return joined(parts);
    }
    if (v == "ladder") {
        std::vector<Mesh> parts;
        for (float x : {-half, half})
            parts.push_back(
                turned_between(f.lean({x, base, z}), f.lean({x, f.top + f.bh, z}), 0.018f, ladder_post, 24, 14));
        int n = 3 + d.pick(3);
        for (int i = 0; i < n; ++i) {
            float y = f.top + f.bh * (0.35f + 0.6f * float(i) / float(n - 1));
            std::vector<vec3> arc;
            for (int k = 0; k <= 16; ++k) {
                float x = half * (-1.0f + 2.0f * float(k) / 16.0f);
                arc.push_back(f.lean({x, y, z - 0.035f * (1.0f - (x / half) * (x / half))}));
            }
            parts.push_back(sweep(arc, rounded_rect_section(0.008f, 0.028f, 0.006f, 3), {}, {0, 0, 1}));
        }
        return joined(parts);
    }
    if (v == "splat") {
        std::vector<Mesh> parts;
        for (float x : {-half, half})
            parts.push_back(
                square_rod(f.lean({x, base, z}), f.lean({x, f.top + f.bh, z}), 0.016f, 0.018f, 0.005f, 0.85f));
        // A crest rail bowed back, and a shaped splat from the seat up into it.
        std::vector<vec3> crest;
        for (int k = 0; k <= 20; ++k) {
            float x = (half + 0.015f) * (-1.0f + 2.0f * float(k) / 20.0f);
            crest.push_back(f.lean({x, f.top + f.bh - 0.03f + 0.02f * (1.0f - (x / half) * (x / half)),
                                    z - 0.03f * (1.0f - (x / half) * (x / half))}));
        }
        parts.push_back(sweep(crest, rounded_rect_section(0.012f, 0.035f, 0.01f, 3), {}, {0, 0, 1}));
        std::vector<vec2> outline;  // a vase-shaped splat: narrow waist low, wide shoulders
        for (int k = 0; k < 24; ++k) {
            float s = float(k) / 23.0f;
            float width = 0.3f * f.w * (0.55f + 0.35f * std::sin(kPi * s) + 0.1f * s);
            outline.push_back({width, f.top + (f.bh - 0.04f) * s});
        }
        Section splat;
        for (vec2 p : outline) splat.push_back(p);
        for (auto it = outline.rbegin(); it != outline.rend(); ++it) splat.push_back({-it->x, it->y});
        // Built lying in xz (z standing for height), then stood up at the back and bent.
        Mesh panel = make_slab(splat, -0.01f, 0.01f, 0.004f, 2, 3);
        displace(panel, [&](vec3 p) {
            return f.lean({p.x, p.z, z + p.y - 0.03f * (1.0f - (p.x / half) * (p.x / half))}) - p;
        });
        parts.push_back(panel);
        return joined(parts);
    }
    if (v == "padded" || v == "upholstered") {
        bool club = v == "upholstered";
        float thick = club ? 0.14f : 0.06f, width = club ? f.w : 0.9f * f.w;
        float y0 = club ? f.h : f.top + 0.06f, y1 = f.top + f.bh;
        // A cushion lying in xz (its outline in x, z where z stands for height), stood up and
        // bent round the sitter.
        Section outline = superellipse_section(0.5f * width, 0.5f * (y1 - y0), club ? 5.0f : 3.2f, 56);
        Mesh panel = make_slab(outline, -0.5f * thick, 0.5f * thick, 0.4f * thick, 4, 6);
        displace(panel, [&](vec3 p) {
            vec3 q(p.x, 0.5f * (y0 + y1) + p.z, f.rear + 0.5f * thick + p.y - (club ? 0.05f : 0.0f));
            q.z -= 0.07f * (2.0f * p.x / width) * (2.0f * p.x / width);
            return f.lean(q) - p;
        });
        if (club) return panel;
        // The office back's spine from under the seat's rear up to the cushion.
        Mesh spine = square_rod({0.0f, f.h + 0.01f, f.rear + 0.02f}, f.lean({0.0f, y0 + 0.1f, f.rear + 0.02f}), 0.035f,
                                0.012f, 0.008f);
        return joined({panel, spine});
    }
    // "tube": an inverted U of bent tube from the seat's rear, a sling panel across its top.
    std::vector<vec3> u = filleted({f.lean({-half, base, z}), f.lean({-half, f.top + f.bh, z}),
                                    f.lean({half, f.top + f.bh, z}), f.lean({half, base, z})},
                                   0.08f, 8);
    Mesh frame = tube(resample_by_length(u, 48), 0.012f, 12);
    Mesh sling = make_slab(rounded_rect_section(half, 0.4f * f.bh * 0.5f, 0.03f, 4), -0.006f, 0.006f, 0.003f, 1, 3);
    displace(sling, [&](vec3 p) {
        return f.lean(
                   {p.x, f.top + 0.72f * f.bh + p.z, z - 0.015f + p.y - 0.02f * (1.0f - (p.x / half) * (p.x / half))}) -
               p;
    });
    return joined({frame, sling});
}

Mesh legs_mesh(const std::string& v, const ChairFrame& f, Dice& d) {
    using namespace geometry;
    const float ix = 0.5f * f.w - 0.05f, iz = 0.5f * f.dp - 0.05f;
    if (v == "turned-splayed" || v == "splayed-ring") {
        bool stool = v == "splayed-ring";
        int n = stool ? 3 + d.pick(2) : 4;
        std::vector<vec3> tops, feet;
        for (int i = 0; i < n; ++i) {
            vec3 top, foot;
            if (stool) {
                float a = 2.0f * kPi * (float(i) + 0.5f) / float(n) + (n == 3 ? 0.5f * kPi : 0.0f);
                float r = 0.5f * std::min(f.w, f.dp) - 0.05f;
                top = {r * std::cos(a), f.h + 0.01f, r * std::sin(a)};
                foot = {(r + f.splay) * std::cos(a), 0.0f, (r + f.splay) * std::sin(a)};
            } else {
                float sx = i % 2 ? 1.0f : -1.0f, sz = i / 2 ? 1.0f : -1.0f;
                top = {sx * (ix - 0.02f), f.h + 0.01f, sz * (iz - 0.02f)};
                foot = {sx * (ix - 0.02f + f.splay), 0.0f, sz * (iz - 0.02f + f.splay)};
            }
            tops.push_back(top);
            feet.push_back(foot);
        }
        std::vector<Mesh> parts;
        for (int i = 0; i < n; ++i)
            parts.push_back(turned_between(feet[size_t(i)], tops[size_t(i)], 0.021f, windsor_leg, 32, 14));
        auto at = [&](int i, float t) { return glm::mix(feet[size_t(i)], tops[size_t(i)], t); };
        if (stool) {
            std::vector<vec3> ring;
            for (int k = 0; k < n; ++k) ring.push_back(at(k, 0.3f));
            ring.push_back(ring.front());
            // A ring of n straight rungs through the legs at 30% height.
            for (int k = 0; k < n; ++k)
                parts.push_back(turned_between(ring[size_t(k)], ring[size_t(k + 1)], 0.012f, rung, 12, 10));
        } else {
            // The H-stretcher: side rungs front to back, a middle rung between them.
            vec3 left = 0.5f * (at(0, 0.35f) + at(2, 0.35f)), right = 0.5f * (at(1, 0.35f) + at(3, 0.35f));
            parts.push_back(turned_between(at(0, 0.35f), at(2, 0.35f), 0.013f, rung, 12, 10));
            parts.push_back(turned_between(at(1, 0.35f), at(3, 0.35f), 0.013f, rung, 12, 10));
            parts.push_back(turned_between(left, right, 0.013f, rung, 12, 10));
        }
        return joined(parts);
    }
    if (v == "turned" || v == "tapered") {
        bool turned = v == "turned";
        std::vector<Mesh> parts;
        vec3 c[4] = {{-ix, 0, -iz}, {ix, 0, -iz}, {-ix, 0, iz}, {ix, 0, iz}};
        for (vec3 p : c) {
            vec3 foot = p + vec3(0.0f, 0.0f, p.z < 0.0f && !turned ? -0.025f : 0.0f);  // rear legs raked back
            vec3 top(p.x, f.h + 0.005f, p.z);
            parts.push_back(turned ? turned_between(foot, top, 0.02f, ladder_post, 24, 14)
                                   : square_rod(foot, top, 0.014f, 0.014f, 0.004f, 1.45f));
        }
        if (turned) {
            // Rungs on all four sides, two at the front.
            for (float y : {0.18f * f.h, 0.34f * f.h}) {
                parts.push_back(turned_between({-ix, y, iz}, {ix, y, iz}, 0.011f, rung, 12, 10));
                parts.push_back(turned_between({-ix, y + 0.04f, -iz}, {-ix, y + 0.04f, iz}, 0.011f, rung, 12, 10));
                parts.push_back(turned_between({ix, y + 0.04f, -iz}, {ix, y + 0.04f, iz}, 0.011f, rung, 12, 10));
            }
            parts.push_back(turned_between({-ix, 0.3f * f.h, -iz}, {ix, 0.3f * f.h, -iz}, 0.011f, rung, 12, 10));
        } else {
            // The apron just under the seat, and a stretcher low down on most.
            float ya = f.h - 0.045f;
            parts.push_back(make_rounded_box({-ix, ya, iz - 0.01f}, {ix, f.h + 0.004f, iz + 0.01f}, 0.004f, 1));
            parts.push_back(make_rounded_box({-ix, ya, -iz - 0.01f}, {ix, f.h + 0.004f, -iz + 0.01f}, 0.004f, 1));
            for (float x : {-ix, ix})
                parts.push_back(make_rounded_box({x - 0.01f, ya, -iz}, {x + 0.01f, f.h + 0.004f, iz}, 0.004f, 1));
            if (d.chance(0.6)) {
                float ys = 0.16f;
                for (float x : {-ix, ix})
                    parts.push_back(
                        square_rod({x, ys, -iz - 0.012f}, {x, ys, iz}, 0.009f, 0.012f, 0.003f, 1.0f, {1, 0, 0}));
                parts.push_back(square_rod({-ix, ys, 0.0f}, {ix, ys, 0.0f}, 0.009f, 0.012f, 0.003f, 1.0f, {0, 0, 1}));
            }
        }
        return joined(parts);
    }
    if (v == "five-star") {
        std::vector<Mesh> parts;
        const float hub = 0.1f, reach = 0.33f;
        // Gas column with its shroud, the tilt mechanism under the seat.
        parts.push_back(turned_between(
            {0, hub - 0.02f, 0}, {0, f.h - 0.05f, 0}, 0.028f, [](float t) { return t < 0.55f ? 1.25f : 0.8f; }, 24,
            20));
        parts.push_back(make_rounded_box({-0.11f, f.h - 0.055f, -0.12f}, {0.11f, f.h + 0.005f, 0.1f}, 0.012f, 2));
        parts.push_back(turned_between(
            {0, hub - 0.04f, 0}, {0, hub + 0.04f, 0}, 0.05f, [](float t) { return 1.0f - 0.3f * t; }, 6, 20));
        for (int i = 0; i < 5; ++i) {
            float a = 2.0f * kPi * float(i) / 5.0f;
            vec3 dir(std::sin(a), 0.0f, std::cos(a));
            vec3 tip = dir * reach + vec3(0, 0.055f, 0);
            // Each arm tapers and dips to its caster.
            std::vector<vec3> arm = bezier(vec3(0, hub, 0), dir * (0.4f * reach) + vec3(0, hub, 0),
                                           dir * (0.8f * reach) + vec3(0, 0.07f, 0), tip, 12);
            parts.push_back(sweep(arm, rounded_rect_section(0.022f, 0.018f, 0.008f, 3),
                                  {.scale = [](float t) { return vec2(1.0f - 0.35f * t); }}, {0, 1, 0}));
            // The caster: a stem down from the arm's tip and a wheel on an axle across the arm.
            parts.push_back(turned_between(
                tip - vec3(0, 0.03f, 0), tip + vec3(0, 0.005f, 0), 0.011f, [](float) { return 1.0f; }, 2, 10));
            vec3 side = glm::normalize(glm::cross(dir, vec3(0, 1, 0)));
            vec3 axle = tip - vec3(0.0f, 0.03f, 0.0f) - 0.015f * dir;
            parts.push_back(turned_between(
                axle - 0.013f * side, axle + 0.013f * side, 0.025f,
                [](float t) { return 1.0f - 0.35f * std::pow(2.0f * t - 1.0f, 4.0f); }, 8, 18));
        }
        return joined(parts);
    }
    if (v == "cantilever") {
        // One tube: seat rail left from the rear to the front, down to the floor, the runner back,
        // across the rear, and the same on the right.
        float x = 0.5f * f.w - 0.02f, y = f.h - 0.012f, zf = 0.5f * f.dp - 0.02f, zr = -0.5f * f.dp + 0.03f;
        std::vector<vec3> corners = {{-x, y, zr},
                                     {-x, y, zf},
                                     {-x, 0.012f, zf + 0.04f},
                                     {-x, 0.012f, zr - 0.06f},
                                     {x, 0.012f, zr - 0.06f},
                                     {x, 0.012f, zf + 0.04f},
                                     {x, y, zf},
                                     {x, y, zr}};
        return tube(resample_by_length(filleted(corners, 0.09f, 8), 90), 0.0125f, 14);
    }
    if (v == "bun") {
        std::vector<Mesh> parts;
        for (float sx : {-1.0f, 1.0f})
            for (float sz : {-1.0f, 1.0f})
                parts.push_back(turned_between(
                    {sx * (0.5f * f.w - 0.06f), 0.0f, sz * (0.5f * f.dp - 0.06f)},
                    {sx * (0.5f * f.w - 0.06f), f.h + 0.005f, sz * (0.5f * f.dp - 0.06f)}, 0.035f,
                    [](float t) { return 0.7f + 0.3f * std::sin(kPi * std::min(1.0f, 0.2f + t)); }, 10, 14));
        return joined(parts);
    }
    return legs_mesh("tapered", f, d);
}

// The right armrest (the left is its mirror image).
Mesh armrest_mesh(const std::string& v, const ChairFrame& f) {
    using namespace geometry;
    const float zf = 0.5f * f.dp - 0.04f, x = f.half_width(zf - 0.03f, 0.03f), ya = f.top + 0.22f;
    const float zr = -f.b + 0.045f - f.tilt * (ya - f.top) + 0.01f;
    if (v == "upholstered") {
        Mesh m = make_rounded_box({0.5f * f.w - 0.01f, f.h, f.rear + 0.02f}, {0.5f * f.w + 0.13f, ya, 0.5f * f.dp},
                                  0.05f, 4);
        // A rolled top, higher at the front.
        displace(m, [&](vec3 p) { return vec3(0.0f, p.y > ya - 0.06f ? 0.02f * (p.z - f.rear) / f.dp : 0.0f, 0.0f); });
        return m;
    }
    if (v == "office-t") {
        Mesh post = square_rod({x + 0.035f, f.h - 0.01f, -0.02f}, {x + 0.035f, ya, -0.02f}, 0.012f, 0.03f, 0.008f, 1.0f,
                               {0, 0, 1});
        Mesh bracket = make_rounded_box({x - 0.08f, f.h - 0.022f, -0.06f}, {x + 0.05f, f.h + 0.002f, 0.02f}, 0.006f, 1);
        Mesh pad = make_rounded_box({x + 0.005f, ya - 0.005f, -0.15f}, {x + 0.065f, ya + 0.03f, 0.12f}, 0.014f, 3);
        return joined({post, bracket, pad});
    }
    if (v == "tube") {
        std::vector<vec3> loop = filleted(
            {{x + 0.01f, ya, zr - 0.01f}, {x + 0.01f, ya, zf}, {x + 0.01f, f.h - 0.012f, zf - 0.06f}}, 0.08f, 8);
        Mesh arm = tube(resample_by_length(loop, 36), 0.011f, 12);
        Mesh pad =
            make_rounded_box({x - 0.008f, ya + 0.006f, zr + 0.06f}, {x + 0.028f, ya + 0.022f, zf - 0.05f}, 0.007f, 2);
        return joined({arm, pad});
    }
    // "windsor" or "dining": a flat arm from the back forward, on a turned support at the front
    // (a square one for the dining chair), with a swept curl at its front end.
    bool turned = v == "windsor";
    std::vector<vec3> arm = catmull_rom(
        std::vector<vec3>{{x - 0.01f, ya, zr}, {x + 0.02f, ya + 0.005f, 0.0f}, {x + 0.035f, ya - 0.01f, zf + 0.02f}},
        20);
    Mesh rail = sweep(arm, rounded_rect_section(0.026f, 0.01f, 0.006f, 3),
                      {.scale = [](float t) { return vec2(1.0f + 0.3f * bump(t, 1.0f, 0.25f), 1.0f); }}, {1, 0, 0});
    vec3 foot(x + 0.02f, f.top - 0.01f, zf - 0.03f), head(x + 0.03f, ya - 0.005f, zf - 0.01f);
    Mesh support = turned ? turned_between(foot, head, 0.013f, spindle, 14, 10)
                          : square_rod(foot, head, 0.012f, 0.012f, 0.003f, 0.9f);
    return joined({rail, support});
}

}  // namespace

void chair(GeneratedModel& g, Dice& d, double coherence) {
    static const std::vector<std::string> families = {"windsor",    "ladder-back", "dining", "office",
                                                      "cantilever", "club",        "stool"};
    const std::string family = d.one_of(families);
    struct Typical {
        const char *seat, *back, *legs, *armrest;
        double arms;
    };
    static const std::map<std::string, Typical> typical = {
        {"windsor", {"saddle", "spindle", "turned-splayed", "windsor", 0.35}},
        {"ladder-back", {"rush", "ladder", "turned", "windsor", 0.2}},
        {"dining", {"panel", "splat", "tapered", "dining", 0.15}},
        {"office", {"padded", "padded", "five-star", "office-t", 0.8}},
        {"cantilever", {"sling", "tube", "cantilever", "tube", 0.3}},
        {"club", {"upholstered", "upholstered", "bun", "upholstered", 0.95}},
        {"stool", {"round", "none", "splayed-ring", "none", 0.0}},
    };
    const Typical& ty = typical.at(family);
    std::string seat =
        choose(d, ty.seat, {"saddle", "rush", "panel", "padded", "sling", "upholstered", "round"}, coherence);
    std::string back =
        family == "stool"
            ? "none"
            : choose(d, ty.back, {"spindle", "ladder", "splat", "padded", "tube", "upholstered"}, coherence);
    std::string legs =
        choose(d, ty.legs, {"turned-splayed", "turned", "tapered", "five-star", "cantilever", "bun", "splayed-ring"},
               coherence);
    bool arms = back != "none" && d.chance(ty.arms);
    std::string armrest =
        arms ? choose(d, ty.armrest, {"windsor", "dining", "office-t", "tube", "upholstered"}, coherence) : "none";

    ChairFrame f{};
    const bool club = family == "club", stool = family == "stool";
    f.w = club ? d.uniform(0.52f, 0.6f) : stool ? d.uniform(0.34f, 0.4f) : d.uniform(0.42f, 0.5f);
    f.dp = club ? d.uniform(0.5f, 0.58f) : stool ? f.w : d.uniform(0.4f, 0.48f);
    f.t = seat == "upholstered" ? d.uniform(0.12f, 0.16f)
          : seat == "padded"    ? 0.07f
          : seat == "rush"      ? 0.05f
                                : d.uniform(0.03f, 0.045f);
    float seat_top = club                 ? d.uniform(0.4f, 0.44f)
                     : stool              ? d.uniform(0.45f, 0.76f)
                     : family == "office" ? d.uniform(0.44f, 0.52f)
                                          : d.uniform(0.43f, 0.48f);
    if (legs == "bun") seat_top = std::min(seat_top, f.t + 0.16f);  // bun feet are short: the seat sits low
    f.h = seat_top - f.t;
    f.top = seat_top;
    f.rear = -0.5f * f.dp;
    f.bh = club ? d.uniform(0.35f, 0.45f) : family == "office" ? d.uniform(0.45f, 0.6f) : d.uniform(0.38f, 0.55f);
    f.tilt = family == "office" || club ? d.uniform(0.12f, 0.22f) : d.uniform(0.05f, 0.16f);
    f.splay = stool ? d.uniform(0.05f, 0.09f) : d.uniform(0.03f, 0.06f);
    static const std::map<std::string, float> exponents = {
        {"saddle", 2.6f}, {"padded", 3.0f}, {"upholstered", 4.5f}, {"round", 2.0f}};
    f.e = exponents.count(seat) ? exponents.at(seat) : 12.0f;
    f.a = seat == "round" ? 0.5f * std::min(f.w, f.dp) : 0.5f * f.w;
    f.b = seat == "round" ? 0.5f * std::min(f.w, f.dp) : 0.5f * f.dp;

    g.style = {{"family", family}, {"seat", seat}, {"back", back}, {"legs", legs}, {"armrest", armrest}};
    add(g, "seat", seat_mesh(seat, f), seat);
    if (back != "none") add(g, "back", back_mesh(back, f, d), back);
    add(g, "legs", legs_mesh(legs, f, d), legs);
    if (arms) add_mirrored_pair(g, "armrest", armrest_mesh(armrest, f), armrest);
}

}  // namespace s2d::database::shapes
