// Birds in flight, at any point of the wing beat. Families and proportions from field-guide measurements
// (body length and wingspan; e.g. house sparrow 15 cm / 23 cm, red-tailed hawk 55 cm / 125 cm,
// herring gull 60 cm / 140 cm, mallard 58 cm / 90 cm, Canada goose 95 cm / 160 cm):
//   songbird   plump body, short conical beak, short rounded wings, notched tail, perching feet
//   raptor     stout body, hooked beak, broad wings with spread primary "fingers", fan tail,
//              taloned feet
//   seabird    slender body, long bill, long narrow pointed gull wings, wedge tail, webbed feet
//   waterfowl  boat-shaped body, long neck and flat bill, pointed swept wings, short tail,
//              webbed feet
// +z is the head, +y up; parts: body, head, wings, tail, legs.
#include <cmath>
#include <map>
#include <numbers>

#include "database/generator/classes.h"

namespace s2d::database::shapes {
namespace {

struct BirdFrame {
    float L;           // body length
    float wx, wy;      // body half width and half height, in body lengths
    vec3 head;         // head centre
    float head_r;      // head radius
    float belly;       // the body's underside height at mid-length
    float wing_raise;  // the wings' stroke, radians about the body's axis: up (a glide's
                       // dihedral, the top of a beat) or down
};

Mesh body_mesh(const std::string& v, const BirdFrame& f) {
    std::vector<geometry::Ring> rings;
    const int stations = 28, around = 24;
    for (int i = 0; i <= stations; ++i) {
        float s = float(i) / float(stations);  // 0 the tail end, 1 the chest
        // A teardrop: fullest a little ahead of the middle, pointed towards the tail.
        float r = std::pow(std::max(0.0f, std::sin(kPi * std::pow(s, 0.85f))), 0.75f);
        if (i == 0 || i == stations) r = 0.0f;
        float yc = 0.1f * f.L * (s - 0.5f) * (v == "boat" ? 0.5f : 1.0f);
        geometry::Ring ring;
        for (int k = 0; k < around; ++k) {
            float a = 2.0f * kPi * float(k) / float(around);
            float y = std::sin(a);
            if (v == "boat" && y < 0.0f) y *= 0.75f;  // flatter underneath
            ring.push_back({r * f.wx * f.L * std::cos(a), yc + r * f.wy * f.L * y, f.L * (s - 0.5f)});
        }
        rings.push_back(std::move(ring));
    }
    return geometry::loft(rings);
}

Mesh head_mesh(const std::string& v, const BirdFrame& f) {
    using namespace geometry;
    std::vector<Mesh> parts;
    Mesh skull = make_ellipsoid(f.head, {0.85f * f.head_r, 0.9f * f.head_r, 1.1f * f.head_r}, 3);
    parts.push_back(skull);
    const float r = f.head_r;
    vec3 base = f.head + vec3(0.0f, -0.1f * r, 0.8f * r);
    std::vector<vec3> path;
    Section section = ellipse_section(0.32f * r, 0.3f * r, 12);
    SweepShape taper{.scale = [](float t) { return vec2(1.0f - 0.97f * t); }};
    if (v == "hooked") {
        path = bezier(base, base + vec3(0, 0.15f * r, 0.6f * r), base + vec3(0, 0.05f * r, 1.1f * r),
                      base + vec3(0, -0.55f * r, 1.05f * r), 16);
        section = ellipse_section(0.3f * r, 0.42f * r, 12);
    } else if (v == "long-bill") {
        path = bezier(base, base + vec3(0, 0, 0.8f * r), base + vec3(0, -0.05f * r, 1.6f * r),
                      base + vec3(0, -0.3f * r, 2.1f * r), 16);
        section = ellipse_section(0.22f * r, 0.3f * r, 12);
        taper.scale = [](float t) { return vec2(1.0f - 0.7f * t, 1.0f - 0.6f * t + 0.25f * bump(t, 0.92f, 0.07f)); };
    } else if (v == "flat-bill") {
        path = {base, base + vec3(0, -0.12f * r, 0.7f * r), base + vec3(0, -0.25f * r, 1.4f * r)};
        section = ellipse_section(0.42f * r, 0.14f * r, 14);
        taper.scale = [](float t) { return vec2(1.0f + 0.2f * t - 0.5f * t * t * t * t, 1.0f - 0.5f * t); };
    } else {  // "short-beak": a small cone
        path = {base, base + vec3(0, -0.05f * r, 0.4f * r), base + vec3(0, -0.12f * r, 0.8f * r)};
    }
    parts.push_back(sweep(path, section, taper, {0, 1, 0}));
    // A long neck from inside the body's chest up into the head (waterfowl), or a short one.
    vec3 chest(0.0f, 0.5f * f.wy * f.L, 0.38f * f.L);
    if (glm::distance(chest, f.head) > 1.5f * r) {
        std::vector<vec3> neck = bezier(chest, chest + vec3(0, 0.3f * (f.head.y - chest.y), 0.2f * f.L),
                                        f.head + vec3(0, -0.8f * r, -0.4f * r), f.head, 16);
        parts.push_back(sweep(neck, ellipse_section(0.6f * r, 0.7f * r, 16),
                              {.scale = [](float t) { return vec2(1.3f - 0.4f * t); }}, {0, 0, 1}));
    }
    return joined(parts);
}

// The right wing, spread along +x from inside the body.
Mesh wing_mesh(const std::string& v, const BirdFrame& f, Dice& d) {
    using namespace geometry;
    // Semi-spans in body lengths: wingspan over bill-to-tail length near 1.5 for songbirds and
    // ducks, 2.2-2.4 for hawks and gulls.
    float semi = v == "rounded" ? 1.1f : v == "broad-fingered" ? 1.4f : v == "long-pointed" ? 1.55f : 1.0f;
    float chord = v == "rounded" ? 0.42f : v == "broad-fingered" ? 0.42f : v == "long-pointed" ? 0.24f : 0.3f;
    semi *= f.L * d.uniform(0.92f, 1.08f);
    chord *= f.L;
    const float root_x = 0.5f * f.wx * f.L, root_z = 0.18f * f.L, root_y = 0.35f * f.wy * f.L;
    std::vector<Ring> rings;
    const int stations = 16;
    for (int i = 0; i <= stations; ++i) {
        float u = float(i) / float(stations);
        float c, le_back, y;
        if (v == "rounded") {
            c = chord * std::sqrt(std::max(0.02f, 1.0f - std::pow(u, 2.2f)));
            le_back = 0.15f * chord * u * u;
            y = 0.12f * semi * u;
        } else if (v == "broad-fingered") {
            c = chord * (1.0f - 0.2f * u);  // broad to the tip, where the fingers start
            le_back = 0.1f * chord * u;
            y = 0.08f * semi * u;
        } else if (v == "long-pointed") {
            c = chord * (1.0f - 0.85f * std::pow(u, 1.4f));
            le_back = 0.55f * chord * std::pow(u, 1.6f);
            y = semi * (0.22f * std::min(u, 0.45f) - 0.2f * std::max(0.0f, u - 0.45f));  // the gull's bent wing
        } else {                                                                         // "pointed"
            c = chord * (1.0f - 0.9f * u);
            le_back = 0.9f * chord * u * u;
            y = 0.06f * semi * u;
        }
        Section foil = airfoil_section(c, 0.12f * (1.0f - 0.5f * u), 20);
        Ring ring;
        for (vec2 p : foil) {
            float x = p.x / c;
            float camber = 0.06f * c * 4.0f * x * (1.0f - x);
            ring.push_back({root_x + semi * u - 0.7f * root_x * (1.0f - u) * (i == 0 ? 1.0f : 0.0f),
                            root_y + y + p.y + camber, root_z - le_back - p.x});
        }
        rings.push_back(std::move(ring));
    }
    std::vector<Mesh> parts{loft(rings)};
    if (v == "broad-fingered") {
        // Five primaries fanned out from the tip's trailing half.
        float tip_c = chord * 0.8f;
        vec3 tip(root_x + semi, root_y + 0.08f * semi, root_z - 0.1f * chord);
        for (int k = 0; k < 5; ++k) {
            float a = -0.35f + 0.22f * float(k);
            vec3 start = tip + vec3(-0.04f * semi, 0.0f, -tip_c * (0.1f + 0.17f * float(k)));
            vec3 dir = glm::normalize(vec3(std::cos(a), 0.03f * float(k), std::sin(a) * 0.9f));
            float len = (0.28f - 0.025f * std::abs(float(k) - 1.5f)) * semi;
            parts.push_back(sweep({start, start + 0.5f * len * dir, start + len * dir},
                                  ellipse_section(0.06f * chord, 0.012f * chord, 10),
                                  {.scale = [](float t) { return vec2(1.0f - 0.6f * t * t, 1.0f); }}, {0, 1, 0}));
        }
    }
    // The wing beat: the whole wing turned about an axis along the body through its root.
    Mesh wing = joined(parts);
    const float c = std::cos(f.wing_raise), sn = std::sin(f.wing_raise);
    for (vec3& p : wing.positions) {
        float x = p.x - 0.5f * root_x, y = p.y - root_y;
        p = {0.5f * root_x + c * x - sn * y, root_y + sn * x + c * y, p.z};
    }
    return wing;
}

Mesh tail_mesh(const std::string& v, const BirdFrame& f) {
    using namespace geometry;
    const float L = f.L, root = -0.38f * L;
    Section outline;
    if (v == "fan") {
        outline.push_back({-0.05f * L, root});
        for (int k = 0; k <= 16; ++k) {
            float a = -0.45f * kPi + 0.9f * kPi * float(k) / 16.0f;
            outline.push_back({0.2f * L * std::sin(a), root - 0.18f * L - 0.2f * L * std::cos(a)});
        }
        outline.push_back({0.05f * L, root});
    } else if (v == "notched") {
        outline = {{-0.05f * L, root},
                   {-0.11f * L, root - 0.42f * L},
                   {0.0f, root - 0.34f * L},
                   {0.11f * L, root - 0.42f * L},
                   {0.05f * L, root}};
    } else if (v == "wedge") {
        outline = {{-0.06f * L, root},
                   {-0.12f * L, root - 0.3f * L},
                   {0.0f, root - 0.36f * L},
                   {0.12f * L, root - 0.3f * L},
                   {0.06f * L, root}};
    } else {  // "short"
        outline = {{-0.06f * L, root},
                   {-0.08f * L, root - 0.16f * L},
                   {0.0f, root - 0.2f * L},
                   {0.08f * L, root - 0.16f * L},
                   {0.06f * L, root}};
    }
    // Densified, so the tail bends smoothly when tilted; make_slab takes either winding.
    std::vector<vec3> closed;
    for (vec2 p : outline) closed.push_back({p, 0.0f});
    closed.push_back(closed.front());
    Section dense;
    std::vector<vec3> even = resample_by_length(closed, 41);
    for (size_t i = 0; i + 1 < even.size(); ++i) dense.push_back({even[i].x, even[i].y});
    Mesh m = make_slab(dense, -0.008f * L, 0.008f * L, 0.004f * L, 1, 4);
    displace(m, [&](vec3 p) { return vec3(0.0f, 0.05f * L - 0.15f * (p.z - root), 0.0f); });
    return m;
}

Mesh legs_mesh(const std::string& v, const BirdFrame& f) {
    using namespace geometry;
    std::vector<Mesh> parts;
    const float L = f.L, r = (v == "taloned" ? 0.022f : 0.014f) * L;
    for (float sx : {-1.0f, 1.0f}) {
        vec3 hip(sx * 0.12f * f.wx * L * 3.0f, f.belly + 0.06f * L, 0.02f * L);
        vec3 knee = hip + vec3(0.0f, -0.12f * L, -0.04f * L), ankle = knee + vec3(0.0f, -0.13f * L, 0.03f * L);
        parts.push_back(tube({hip, knee, ankle}, r, 8));
        // Three toes forward, one back.
        for (int k = 0; k < 4; ++k) {
            float a = k == 3 ? kPi : -0.45f + 0.45f * float(k);
            vec3 dir(std::sin(a) * 0.9f, -0.15f, std::cos(a));
            float len = (k == 3 ? 0.06f : 0.09f) * L;
            vec3 tip = ankle + len * dir;
            std::vector<vec3> toe = {ankle, ankle + 0.5f * len * dir + vec3(0, 0.005f * L, 0), tip};
            if (v == "taloned") toe.push_back(tip + vec3(0.0f, -0.03f * L, 0.01f * L * dir.z));
            parts.push_back(
                sweep(toe, circle_section(0.6f * r, 8), {.scale = [](float t) { return vec2(1.0f - 0.7f * t); }}));
        }
        if (v == "webbed") {
            Section web;
            for (int k = 0; k < 3; ++k) {
                float a = -0.45f + 0.45f * float(k);
                web.push_back({ankle.x + 0.085f * L * std::sin(a) * 0.9f, ankle.z + 0.085f * L * std::cos(a)});
            }
            web.push_back({ankle.x, ankle.z});
            Mesh m = make_slab(web, ankle.y - 0.013f * L - 0.002f * L, ankle.y - 0.013f * L + 0.002f * L, 0.0f, 0, 2);
            parts.push_back(m);
        }
    }
    return joined(parts);
}

}  // namespace

void bird(GeneratedModel& g, Dice& d, double coherence) {
    static const std::vector<std::string> families = {"songbird", "raptor", "seabird", "waterfowl"};
    const std::string family = d.one_of(families);
    struct Typical {
        const char *body, *head, *wings, *tail, *legs;
    };
    static const std::map<std::string, Typical> typical = {
        {"songbird", {"plump", "short-beak", "rounded", "notched", "perching"}},
        {"raptor", {"stout", "hooked", "broad-fingered", "fan", "taloned"}},
        {"seabird", {"slender", "long-bill", "long-pointed", "wedge", "webbed"}},
        {"waterfowl", {"boat", "flat-bill", "pointed", "short", "webbed"}}};
    const Typical& ty = typical.at(family);
    std::string body = choose(d, ty.body, {"plump", "stout", "slender", "boat"}, coherence);
    std::string head = choose(d, ty.head, {"short-beak", "hooked", "long-bill", "flat-bill"}, coherence);
    std::string wings = choose(d, ty.wings, {"rounded", "broad-fingered", "long-pointed", "pointed"}, coherence);
    std::string tail = choose(d, ty.tail, {"notched", "fan", "wedge", "short"}, coherence);
    bool has_legs = d.chance(0.7);
    std::string legs = has_legs ? choose(d, ty.legs, {"perching", "taloned", "webbed"}, coherence) : "none";
    g.style = {{"family", family}, {"body", body}, {"head", head}, {"wings", wings}, {"tail", tail}, {"legs", legs}};

    BirdFrame f{};
    f.L = family == "songbird"    ? d.uniform(0.13f, 0.17f)
          : family == "waterfowl" ? d.uniform(0.5f, 0.95f)
                                  : d.uniform(0.45f, 0.65f);
    static const std::map<std::string, vec2> girth = {
        {"plump", {0.21f, 0.22f}}, {"stout", {0.17f, 0.18f}}, {"slender", {0.13f, 0.14f}}, {"boat", {0.18f, 0.14f}}};
    f.wx = girth.at(body).x;
    f.wy = girth.at(body).y;
    f.head_r = (family == "songbird" ? 0.14f : family == "raptor" ? 0.12f : 0.09f) * f.L;
    bool long_neck = head == "flat-bill";
    f.head =
        long_neck ? vec3(0.0f, 0.42f * f.L, 0.62f * f.L) : vec3(0.0f, 0.6f * f.wy * f.L, 0.5f * f.L + 0.35f * f.head_r);
    f.belly = -f.wy * f.L;
    // Birds are drawn at any point of the wing beat, gliding birds mostly level or raised.
    f.wing_raise = family == "raptor" ? d.uniform(0.0f, 0.35f) : d.uniform(-0.25f, 0.5f);
    add(g, "body", body_mesh(body, f), body);
    add(g, "head", head_mesh(head, f), head);
    add_mirrored_pair(g, "wings", wing_mesh(wings, f, d), wings);
    add(g, "tail", tail_mesh(tail, f), tail);
    if (has_legs) add(g, "legs", legs_mesh(legs, f), legs);
}

}  // namespace s2d::database::shapes
