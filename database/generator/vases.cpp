// Vases and vessels, thrown on a wheel: lathed profiles through a few control points
// (catmull_rom), walls with real thickness where the opening shows. Families from ceramic
// typology, sizes from museum catalogue ranges:
//   amphora    ovoid body tapering to a small foot, narrow neck with a flared or rolled lip, two
//              handles from neck to shoulder (height 0.4-0.7 m)
//   bottle     round or ovoid body with a long thin neck (0.25-0.4 m)
//   jug        wide body, short neck with a pouring lip, one handle at the back, sometimes a
//              spout at the front (a ewer; 0.2-0.3 m)
//   bowl       wide open shell on a ring foot (diameter 0.2-0.35 m)
//   cylinder   a straight or waisted cylinder, open, with a rolled lip (0.2-0.4 m)
// +y up; the front (+z) is where a spout points, handles sit at the back or the sides;
// parts: body, neck, handle, base, spout.
#include <cmath>
#include <map>
#include <numbers>

#include "database/generator/classes.h"
#include "engine/geometry/curves.h"

namespace s2d::database::shapes {
namespace {

struct VaseFrame {
    float H, R;        // body height and greatest radius
    float foot;        // height of the base part
    float shoulder_r;  // radius where body and neck meet
    float neck_h;      // neck height
};

// The body's outside through a few (radius, height) control points, sampled smoothly.
std::vector<vec2> profile(const std::vector<vec2>& controls, int samples = 26) {
    return geometry::catmull_rom(controls, samples);
}

Mesh body_mesh(const std::string& v, const VaseFrame& f) {
    using namespace geometry;
    const float y0 = f.foot - 0.004f, H = f.H, R = f.R;
    if (v == "bowl") {
        std::vector<vec2> out = profile({{0.0f, y0},
                                         {0.45f * R, y0 + 0.02f * H},
                                         {0.85f * R, y0 + 0.3f * H},
                                         {R, y0 + 0.75f * H},
                                         {1.02f * R, y0 + H}});
        return make_shell_of_revolution(out, 0.02f * R + 0.004f, 44);
    }
    if (v == "cylinder" || v == "waisted") {
        float waist = v == "waisted" ? 0.82f : 1.0f;
        std::vector<vec2> out = profile(
            {{0.0f, y0}, {0.96f * R, y0 + 0.004f}, {R, y0 + 0.1f * H}, {waist * R, y0 + 0.55f * H}, {R, y0 + H}});
        return make_shell_of_revolution(out, 0.035f * R, 44);
    }
    std::vector<vec2> c;
    const float top = y0 + H, s = f.shoulder_r;
    if (v == "ovoid")
        c = {{0.0f, y0},          {0.45f * R, y0 + 0.02f * H}, {0.85f * R, y0 + 0.3f * H},
             {R, y0 + 0.62f * H}, {0.7f * R, y0 + 0.9f * H},   {s, top},
             {0.0f, top + 0.004f}};
    else if (v == "globe")
        c = {{0.0f, y0},
             {0.5f * R, y0 + 0.03f * H},
             {0.95f * R, y0 + 0.3f * H},
             {0.98f * R, y0 + 0.58f * H},
             {0.6f * R, y0 + 0.9f * H},
             {s, top},
             {0.0f, top + 0.004f}};
    else if (v == "pear")
        c = {{0.0f, y0},
             {0.6f * R, y0 + 0.02f * H},
             {R, y0 + 0.25f * H},
             {0.8f * R, y0 + 0.6f * H},
             {0.55f * R, y0 + 0.85f * H},
             {s, top},
             {0.0f, top + 0.004f}};
    else
        c = {{0.0f, y0},          {0.65f * R, y0 + 0.02f * H}, {0.95f * R, y0 + 0.35f * H},
             {R, y0 + 0.7f * H},  {0.85f * R, y0 + 0.93f * H}, {s, top},
             {0.0f, top + 0.004f}};  // "squat"
    std::vector<vec2> out = profile(c, 32);
    out.front().x = 0.0f;
    out.back().x = 0.0f;
    Mesh m = make_revolution(out, 48);
    orient_outward(m);
    return m;
}

Mesh neck_mesh(const std::string& v, const VaseFrame& f) {
    using namespace geometry;
    const float y0 = f.foot + f.H - 0.03f * f.H, h = f.neck_h, r = f.shoulder_r * 0.92f;
    if (v == "rolled-rim") {
        // A bead round an open body's rim (bowls and cylinders).
        std::vector<vec2> loop;
        for (vec2 p : circle_section(0.05f * f.R + 0.004f, 16)) loop.push_back(p + vec2(1.02f * f.R, f.foot + f.H));
        return make_revolution_loop(loop, 44);
    }
    std::vector<vec2> c;
    if (v == "flared")
        c = {{r, y0}, {0.8f * r, y0 + 0.45f * h}, {0.95f * r, y0 + 0.8f * h}, {1.6f * r, y0 + h}};
    else if (v == "rolled")
        c = {{r, y0}, {0.82f * r, y0 + 0.6f * h}, {0.9f * r, y0 + 0.9f * h}, {1.15f * r, y0 + h}};
    else if (v == "pouring-lip")
        c = {{r, y0}, {0.9f * r, y0 + 0.5f * h}, {1.1f * r, y0 + 0.85f * h}, {1.35f * r, y0 + h}};
    else
        c = {{r, y0}, {0.85f * r, y0 + 0.4f * h}, {0.85f * r, y0 + 0.9f * h}, {0.92f * r, y0 + h}};  // "straight"
    Mesh m = make_shell_of_revolution(profile(c, 16), 0.12f * r + 0.002f, 36);
    if (v == "pouring-lip") {
        // Pull the rim forward into a lip at the front.
        displace(m, [&](vec3 p) {
            float up = std::max(0.0f, (p.y - (y0 + 0.6f * h)) / (0.4f * h));
            float front = std::max(0.0f, p.z) / (1.4f * r);
            float pull = up * up * std::pow(front, 3.0f);
            return vec3(0.0f, 0.25f * h * pull, 0.45f * r * pull);
        });
    }
    return m;
}

Mesh base_mesh(const std::string& v, const VaseFrame& f) {
    using namespace geometry;
    const float R = f.R, y1 = f.foot;
    if (v == "pedestal") {
        std::vector<vec2> c = profile({{0.0f, 0.0f},
                                       {0.45f * R, 0.0f},
                                       {0.42f * R, 0.12f * y1},
                                       {0.22f * R, 0.5f * y1},
                                       {0.2f * R, 0.85f * y1},
                                       {0.3f * R, y1},
                                       {0.0f, y1}},
                                      32);
        c.front().x = c.back().x = 0.0f;
        Mesh m = make_revolution(c, 48);
        orient_outward(m);
        return m;
    }
    if (v == "ring") {
        std::vector<vec2> c =
            profile({{0.34f * R, 0.0f}, {0.4f * R, 0.1f * y1}, {0.38f * R, 0.7f * y1}, {0.32f * R, y1}}, 12);
        return make_shell_of_revolution(c, 0.06f * R, 48);
    }
    return make_slab(circle_section(0.5f * R, 48), 0.0f, y1, 0.3f * y1, 3, 3);  // "disc"
}

// A handle: a ribbon of elliptical section along a curve from `a` (upper) out and down to `b`.
Mesh handle_between(vec3 a, vec3 b, vec3 out, float reach, float r) {
    std::vector<vec3> path =
        geometry::bezier(a - 0.3f * reach * out, a + 1.1f * reach * out + vec3(0, 0.25f * reach, 0),
                         b + 1.0f * reach * out + vec3(0, 0.1f * reach, 0), b - 0.3f * reach * out, 24);
    return geometry::sweep(path, geometry::ellipse_section(1.5f * r, 0.8f * r, 12), {}, out);
}

}  // namespace

void vase(GeneratedModel& g, Dice& d, double coherence) {
    static const std::vector<std::string> families = {"amphora", "bottle", "jug", "bowl", "cylinder"};
    const std::string family = d.one_of(families);
    struct Typical {
        const char *body, *neck, *handle, *base;
    };
    static const std::map<std::string, Typical> typical = {{"amphora", {"ovoid", "flared", "two", "pedestal"}},
                                                           {"bottle", {"globe", "straight", "none", "disc"}},
                                                           {"jug", {"squat", "pouring-lip", "one", "disc"}},
                                                           {"bowl", {"bowl", "rolled-rim", "none", "ring"}},
                                                           {"cylinder", {"cylinder", "rolled-rim", "none", "disc"}}};
    const Typical& ty = typical.at(family);
    const bool open = family == "bowl" || family == "cylinder";
    // Open vessels take open bodies and a rim; closed ones a closed body and a neck.
    std::string body = open ? choose(d, ty.body, {"bowl", "cylinder", "waisted"}, coherence)
                            : choose(d, ty.body, {"ovoid", "globe", "pear", "squat"}, coherence);
    std::string neck = open ? (d.chance(0.75) ? "rolled-rim" : "none")
                            : choose(d, ty.neck, {"flared", "rolled", "straight", "pouring-lip"}, coherence);
    std::string handle =
        open ? (d.chance(0.15) ? "two" : "none") : choose(d, ty.handle, {"none", "one", "two"}, coherence);
    std::string base = choose(d, ty.base, {"pedestal", "ring", "disc"}, coherence);
    bool spout = family == "jug" && d.chance(0.35);
    if (spout && neck == "pouring-lip") neck = "straight";

    VaseFrame f{};
    if (family == "amphora")
        f.H = d.uniform(0.35f, 0.55f), f.R = d.uniform(0.14f, 0.2f);
    else if (family == "bottle")
        f.H = d.uniform(0.16f, 0.24f), f.R = d.uniform(0.09f, 0.13f);
    else if (family == "jug")
        f.H = d.uniform(0.16f, 0.22f), f.R = d.uniform(0.08f, 0.11f);
    else if (family == "bowl")
        f.H = d.uniform(0.07f, 0.12f), f.R = d.uniform(0.1f, 0.17f);
    else
        f.H = d.uniform(0.2f, 0.38f), f.R = d.uniform(0.06f, 0.1f);
    f.foot = base == "pedestal" ? d.uniform(0.06f, 0.1f) + 0.1f * f.H : d.uniform(0.012f, 0.025f);
    f.shoulder_r = (family == "bottle" ? d.uniform(0.18f, 0.25f)
                    : family == "jug"  ? d.uniform(0.45f, 0.6f)
                                       : d.uniform(0.3f, 0.4f)) *
                   f.R;
    f.neck_h = (family == "bottle" ? d.uniform(0.7f, 1.1f)
                : family == "jug"  ? d.uniform(0.2f, 0.3f)
                                   : d.uniform(0.3f, 0.45f)) *
               f.H;
    if (open && body == "bowl") f.H = std::min(f.H, 0.8f * f.R);

    g.style = {{"family", family}, {"body", body}, {"neck", neck},
               {"handle", handle}, {"base", base}, {"spout", spout ? "spout" : "none"}};
    add(g, "base", base_mesh(base, f), base);
    add(g, "body", body_mesh(body, f), body);
    if (neck != "none") add(g, "neck", neck_mesh(neck, f), neck);
    const float top = f.foot + f.H;
    if (handle == "one") {
        // At the back, from the neck down to the body's widest part.
        vec3 a(0.0f, neck == "none" ? top - 0.1f * f.H : top + 0.6f * f.neck_h,
               -(neck == "none" ? f.R : 0.9f * f.shoulder_r));
        vec3 b(0.0f, f.foot + 0.45f * f.H, -0.92f * f.R);
        add(g, "handle", handle_between(a, b, {0, 0, -1}, 0.45f * f.R, 0.05f * f.R + 0.003f), handle);
    } else if (handle == "two") {
        vec3 a(neck == "none" || open ? 0.98f * f.R : 0.9f * f.shoulder_r,
               open ? top - 0.15f * f.H : top + 0.55f * f.neck_h, 0.0f);
        vec3 b(0.75f * f.R, f.foot + 0.75f * f.H, 0.0f);
        if (open) b = {0.9f * f.R, f.foot + 0.35f * f.H, 0.0f};
        add_mirrored_pair(g, "handle", handle_between(a, b, {1, 0, 0}, 0.35f * f.R, 0.045f * f.R + 0.003f), handle);
    }
    if (spout) {
        std::vector<vec3> path =
            geometry::bezier({0.0f, f.foot + 0.45f * f.H, 0.6f * f.R}, {0.0f, f.foot + 0.6f * f.H, 1.1f * f.R},
                             {0.0f, f.foot + 0.85f * f.H, 1.2f * f.R}, {0.0f, top + 0.2f * f.neck_h, 1.45f * f.R}, 20);
        add(g, "spout",
            geometry::sweep(path, geometry::circle_section(0.16f * f.R, 14),
                            {.scale = [](float t) { return vec2(1.0f - 0.55f * t); }}, {0, 0, 1}),
            "spout");
    }
}

}  // namespace s2d::database::shapes
