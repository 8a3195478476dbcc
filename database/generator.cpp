#include "database/generator.h"

#include <cmath>
#include <numbers>
#include <random>

#include <glm/gtc/matrix_transform.hpp>

#include "engine/geometry/primitives.h"

namespace s2d::database {
namespace {

using geometry::Mesh;
using geometry::NamedMesh;
using glm::vec3;
constexpr float kPi = std::numbers::pi_v<float>;

// Per-model random source: the collection seed, the class and the index decide everything.
struct Dice {
    std::mt19937_64 rng;
    Dice(uint64_t seed, ObjectClass c, int index) : rng(seed * 1000003u + uint64_t(c) * 7919u + uint64_t(index) * 104729u) {}
    float uniform(float a, float b) { return std::uniform_real_distribution<float>(a, b)(rng); }
    int pick(int n) { return std::uniform_int_distribution<int>(0, n - 1)(rng); }
    bool chance(double p) { return std::uniform_real_distribution<double>(0.0, 1.0)(rng) < p; }
};

// A part's variant: the family's choice with probability `coherence`, else any of `options`.
std::string choose(Dice& d, const std::string& family_choice, const std::vector<std::string>& options, double coherence) {
    if (d.chance(coherence)) return family_choice;
    return options[size_t(d.pick(int(options.size())))];
}

Mesh box(vec3 lo, vec3 hi) { return geometry::make_box(lo, hi, 4); }
Mesh rod(vec3 a, vec3 b, float r) { return geometry::make_cylinder_between(a, b, r, 16, 6); }

// A disc (a flat capped cylinder) about the y axis with slightly rounded rim.
Mesh disc(vec3 centre, float radius, float thickness, int segments = 48) {
    std::vector<glm::vec2> profile;
    for (int i = 0; i <= 6; ++i) {
        float t = float(i) / 6.0f;
        float bulge = 1.0f - 0.08f * (2.0f * t - 1.0f) * (2.0f * t - 1.0f);
        profile.push_back({radius * bulge, centre.y - 0.5f * thickness + thickness * t});
    }
    Mesh m = geometry::make_revolution(profile, segments);
    for (glm::vec3& p : m.positions) p += vec3(centre.x, 0.0f, centre.z);
    return m;
}

// A flat wing-like slab in the xz plane: leading/trailing edge x and z of root and tip.
Mesh planform(vec3 root_front, vec3 root_back, vec3 tip_front, vec3 tip_back, float thickness) {
    // Corner index bits: 0 +x (tip side for the right wing), 1 +y (top), 2 +z (front).
    float h = 0.5f * thickness;
    bool right = tip_front.x > root_front.x;
    vec3 lo_x_back = right ? root_back : tip_back, hi_x_back = right ? tip_back : root_back;
    vec3 lo_x_front = right ? root_front : tip_front, hi_x_front = right ? tip_front : root_front;
    vec3 c[8] = {lo_x_back - vec3(0, h, 0), hi_x_back - vec3(0, h, 0), lo_x_back + vec3(0, h, 0), hi_x_back + vec3(0, h, 0),
                 lo_x_front - vec3(0, h, 0), hi_x_front - vec3(0, h, 0), lo_x_front + vec3(0, h, 0), hi_x_front + vec3(0, h, 0)};
    return geometry::make_hexahedron(c, 4);
}

Mesh mirrored_x(Mesh m) {
    geometry::apply(m, glm::scale(glm::mat4(1.0f), vec3(-1.0f, 1.0f, 1.0f)));
    return m;
}

void add(GeneratedModel& g, const std::string& name, Mesh m, const std::string& variant) {
    NamedMesh n;
    n.name = name;
    n.mesh = std::move(m);
    n.extras = {{"label", label_of_node(name)}, {"variant", variant}};
    g.pieces.push_back(std::move(n));
}

// ---- chairs -----------------------------------------------------------------------------
void chair(GeneratedModel& g, Dice& d, double coherence) {
    static const std::vector<std::string> families = {"square-solid", "round-solid", "square-slats", "round-spindles", "swivel-office"};
    std::string family = families[size_t(d.pick(int(families.size())))];
    std::string seat_shape = choose(d, family.starts_with("round") ? "round" : "square", {"square", "round"}, coherence);
    std::string back_type = choose(d, family.ends_with("slats") ? "slats" : family.ends_with("spindles") ? "spindles" : "solid",
                                   {"solid", "slats", "spindles"}, coherence);
    std::string base = choose(d, family == "swivel-office" ? "swivel" : family.starts_with("round") ? "pedestal" : "four",
                              {"four", "pedestal", "swivel"}, coherence);
    std::string profile = choose(d, family.starts_with("round") ? "round" : "square", {"square", "round"}, coherence);
    bool arms = d.chance(family == "swivel-office" ? 0.7 : 0.35);
    g.style = {{"family", family}, {"seat", seat_shape}, {"back", back_type}, {"legs", base}, {"profile", profile}, {"armrest", arms}};

    float w = d.uniform(0.42f, 0.54f), dep = d.uniform(0.40f, 0.50f), t = d.uniform(0.04f, 0.07f), h = d.uniform(0.42f, 0.48f);
    float bh = d.uniform(0.35f, 0.55f), tilt = d.uniform(0.03f, 0.2f);
    // Seat.
    if (seat_shape == "round") add(g, "seat", disc({0, h + 0.5f * t, 0}, 0.5f * std::max(w, dep), t), "round");
    else add(g, "seat", box({-0.5f * w, h, -0.5f * dep}, {0.5f * w, h + t, 0.5f * dep}), "square");
    float top = h + t, rear = -0.5f * dep;
    // Back: leaning back by `tilt` over its height, touching the seat's top rear.
    auto lean = [&](vec3 p) { return vec3(p.x, p.y, p.z - tilt * (p.y - top)); };
    if (back_type == "solid") {
        Mesh panel = seat_shape == "round" ? disc({0, 0, 0}, 0.5f * w, 0.035f) : box({-0.5f * w, -0.5f * bh, -0.0175f}, {0.5f * w, 0.5f * bh, 0.0175f});
        if (seat_shape == "round") {  // a round panel stands upright: turn the disc about x
            geometry::apply(panel, glm::rotate(glm::mat4(1.0f), 0.5f * kPi, vec3(1, 0, 0)));
            geometry::apply(panel, glm::scale(glm::mat4(1.0f), vec3(1.0f, bh / w, 1.0f)));
        }
        geometry::apply(panel, glm::translate(glm::mat4(1.0f), vec3(0, top + 0.5f * bh, rear + 0.02f)));
        for (vec3& p : panel.positions) p = lean(p);
        add(g, "back", panel, "solid");
    } else {
        Mesh back;
        float post = 0.03f;
        auto bar = [&](vec3 a, vec3 b, float r) { return back_type == "spindles" ? rod(a, b, r) : box(glm::min(a, b) - vec3(r), glm::max(a, b) + vec3(r)); };
        for (float x : {-0.5f * w + post, 0.5f * w - post}) geometry::append(back, bar(lean({x, top, rear + post}), lean({x, top + bh, rear + post}), post));
        geometry::append(back, bar(lean({-0.5f * w + post, top + bh - post, rear + post}), lean({0.5f * w - post, top + bh - post, rear + post}), post));
        int n = back_type == "slats" ? 3 + d.pick(3) : 4 + d.pick(3);
        for (int i = 1; i <= n; ++i) {
            float x = -0.5f * w + post + (w - 2 * post) * float(i) / float(n + 1);
            float r = back_type == "slats" ? 0.018f : 0.01f;
            geometry::append(back, bar(lean({x, top, rear + post}), lean({x, top + bh - post, rear + post}), r));
        }
        add(g, "back", back, back_type);
    }
    // Legs (all of them one part).
    if (base == "four") {
        float inset = 0.04f, r = profile == "round" ? 0.02f : 0.022f;
        // Under a round seat the legs stand on a circle inside it, not at a square's corners.
        float lx = seat_shape == "round" ? 0.3f * std::max(w, dep) : 0.5f * w - inset;
        float lz = seat_shape == "round" ? 0.3f * std::max(w, dep) : 0.5f * dep - inset;
        int k = 0;
        for (float x : {-lx, lx})
            for (float z : {-lz, lz}) {
                Mesh leg = profile == "round" ? rod({x, 0, z}, {x, h, z}, r) : box({x - r, 0, z - r}, {x + r, h, z + r});
                add(g, "legs." + std::to_string(k++), leg, "four-" + profile);
            }
    } else {
        Mesh legs = rod({0, 0.05f, 0}, {0, h, 0}, 0.035f);
        if (base == "pedestal") {
            geometry::append(legs, disc({0, 0.025f, 0}, 0.22f, 0.05f));
        } else {
            for (int i = 0; i < 5; ++i) {
                float a = 2.0f * kPi * float(i) / 5.0f;
                Mesh foot = box({-0.02f, 0.0f, 0.0f}, {0.02f, 0.05f, 0.28f});
                geometry::apply(foot, glm::rotate(glm::mat4(1.0f), a, vec3(0, 1, 0)));
                geometry::append(legs, foot);
            }
        }
        add(g, "legs", legs, base);
    }
    // Armrests: one per side, mirrored.
    if (arms) {
        float ah = d.uniform(0.18f, 0.26f), ax = 0.5f * w - 0.02f;
        Mesh arm = box({ax - 0.02f, top, -0.1f}, {ax + 0.02f, top + ah, -0.06f});
        geometry::append(arm, box({ax - 0.03f, top + ah, rear + 0.02f}, {ax + 0.03f, top + ah + 0.03f, 0.5f * dep - 0.02f}));
        add(g, "armrest.right", arm, profile);
        add(g, "armrest.left", mirrored_x(arm), profile);
    }
}

// ---- tables -----------------------------------------------------------------------------
void table(GeneratedModel& g, Dice& d, double coherence) {
    static const std::vector<std::string> families = {"square-four", "round-pedestal", "long-trestle"};
    std::string family = families[size_t(d.pick(3))];
    std::string top_shape = choose(d, family == "round-pedestal" ? "round" : family == "long-trestle" ? "long" : "square",
                                   {"square", "round", "long"}, coherence);
    std::string base = choose(d, family == "round-pedestal" ? "pedestal" : family == "long-trestle" ? "trestle" : "four",
                              {"four", "pedestal", "trestle"}, coherence);
    g.style = {{"family", family}, {"top", top_shape}, {"legs", base}};
    float h = d.uniform(0.70f, 0.76f), t = d.uniform(0.03f, 0.06f);
    float w = top_shape == "long" ? d.uniform(1.3f, 1.8f) : d.uniform(0.8f, 1.1f), dep = top_shape == "long" ? d.uniform(0.7f, 0.9f) : w;
    if (top_shape == "round") add(g, "top", disc({0, h + 0.5f * t, 0}, 0.5f * w, t), "round");
    else add(g, "top", box({-0.5f * w, h, -0.5f * dep}, {0.5f * w, h + t, 0.5f * dep}), top_shape);
    float span_x = top_shape == "round" ? 0.35f * w : 0.5f * w - 0.06f, span_z = top_shape == "round" ? 0.35f * w : 0.5f * dep - 0.06f;
    if (base == "four") {
        int k = 0;
        for (float x : {-span_x, span_x})
            for (float z : {-span_z, span_z}) add(g, "legs." + std::to_string(k++), box({x - 0.03f, 0, z - 0.03f}, {x + 0.03f, h, z + 0.03f}), "four");
    } else if (base == "pedestal") {
        Mesh legs = rod({0, 0.04f, 0}, {0, h, 0}, 0.06f);
        geometry::append(legs, disc({0, 0.02f, 0}, 0.3f, 0.04f));
        add(g, "legs", legs, "pedestal");
    } else {
        Mesh legs;
        for (float x : {-span_x + 0.05f, span_x - 0.05f}) {
            geometry::append(legs, box({x - 0.03f, 0.0f, -span_z}, {x + 0.03f, 0.05f, span_z}));
            geometry::append(legs, box({x - 0.03f, 0.05f, -0.05f}, {x + 0.03f, h, 0.05f}));
        }
        add(g, "legs", legs, "trestle");
    }
}

// ---- airplanes --------------------------------------------------------------------------
Mesh fuselage_mesh(float length, float radius, float nose) {
    std::vector<glm::vec2> profile;
    for (int i = 0; i <= 40; ++i) {
        float t = float(i) / 40.0f;
        float r = radius;
        if (t < nose) r *= std::sqrt(std::max(0.0f, 1.0f - (1.0f - t / nose) * (1.0f - t / nose)));
        if (t > 0.7f) r *= 1.0f - 0.75f * (t - 0.7f) / 0.3f;
        profile.push_back({std::max(r, 0.004f), -0.5f * length + length * t});
    }
    profile.front().x = 0.0f;
    Mesh m = geometry::make_revolution(profile, 32);
    // Along +y after revolution, nose at -y: turn so the nose points to +z.
    geometry::apply(m, glm::rotate(glm::mat4(1.0f), -0.5f * kPi, vec3(1, 0, 0)));
    return m;
}

void airplane(GeneratedModel& g, Dice& d, double coherence) {
    static const std::vector<std::string> families = {"airliner", "fighter", "propeller"};
    std::string family = families[size_t(d.pick(3))];
    std::string wing = choose(d, family == "airliner" ? "swept" : family == "fighter" ? "delta" : "straight", {"straight", "swept", "delta"}, coherence);
    std::string tail = choose(d, family == "fighter" ? "delta" : "straight", {"straight", "delta"}, coherence);
    bool engines = d.chance(family == "airliner" ? 0.9 : 0.1);
    g.style = {{"family", family}, {"wings", wing}, {"tail", tail}, {"engines", engines}};
    float L = d.uniform(0.9f, 1.1f), R = d.uniform(0.045f, 0.075f);
    add(g, "fuselage", fuselage_mesh(L, R, family == "fighter" ? 0.3f : 0.15f), family);
    float span = d.uniform(0.4f, 0.55f) * (wing == "delta" ? 0.8f : 1.0f);
    float root = wing == "delta" ? 0.45f * L : d.uniform(0.16f, 0.22f);
    float tip = wing == "delta" ? 0.03f : wing == "swept" ? 0.4f * root : 0.8f * root;
    float sweep = wing == "straight" ? 0.02f : wing == "swept" ? 0.22f : 0.35f * L;
    float wz = wing == "delta" ? -0.05f : 0.05f;
    Mesh right = planform({R * 0.6f, 0, wz + 0.5f * root}, {R * 0.6f, 0, wz - 0.5f * root}, {span, 0, wz + 0.5f * root - sweep},
                          {span, 0, wz + 0.5f * root - sweep - tip}, 0.018f);
    add(g, "wings.right", right, wing);
    add(g, "wings.left", mirrored_x(right), wing);
    float tz = -0.5f * L + 0.08f;
    float tspan = 0.16f, troot = tail == "delta" ? 0.14f : 0.09f;
    Mesh stab = planform({R * 0.3f, 0.0f, tz + troot}, {R * 0.3f, 0.0f, tz}, {tspan, 0.0f, tz + (tail == "delta" ? 0.02f : troot - 0.03f)},
                         {tspan, 0.0f, tz + (tail == "delta" ? 0.0f : 0.01f)}, 0.012f);
    add(g, "horizontal_tail.right", stab, tail);
    add(g, "horizontal_tail.left", mirrored_x(stab), tail);
    Mesh fin = planform({0, 0, tz + troot + 0.02f}, {0, 0, tz}, {0.16f, 0, tz + 0.04f}, {0.16f, 0, tz - 0.02f}, 0.012f);
    geometry::apply(fin, glm::rotate(glm::mat4(1.0f), 0.5f * kPi, vec3(0, 0, 1)));  // the planform's x becomes +y
    geometry::apply(fin, glm::translate(glm::mat4(1.0f), vec3(0, R * 0.5f, 0)));
    add(g, "vertical_tail", fin, tail);
    if (engines) {
        float ex = 0.45f * span, ez = wz + 0.2f * root;
        Mesh e = rod({ex, -0.05f, ez + 0.12f}, {ex, -0.05f, ez - 0.08f}, 0.035f);
        geometry::append(e, box({ex - 0.008f, -0.03f, ez - 0.04f}, {ex + 0.008f, 0.0f, ez + 0.06f}));  // pylon
        add(g, "engines.right", e, "podded");
        add(g, "engines.left", mirrored_x(e), "podded");
    }
}

// ---- birds ------------------------------------------------------------------------------
void bird(GeneratedModel& g, Dice& d, double coherence) {
    static const std::vector<std::string> families = {"songbird", "raptor", "seabird"};
    std::string family = families[size_t(d.pick(3))];
    std::string wing = choose(d, family == "seabird" ? "long" : family == "raptor" ? "broad" : "short", {"short", "broad", "long"}, coherence);
    std::string tail = choose(d, family == "raptor" ? "fan" : "narrow", {"fan", "narrow"}, coherence);
    // The body and the head follow the family too, so a placed body tells what head, wings and
    // tail go with it: a plump songbird with a short beak, a stout raptor with a hooked one, a
    // slender seabird with a long bill.
    std::string body = choose(d, family == "songbird" ? "plump" : family == "raptor" ? "stout" : "slender", {"plump", "stout", "slender"}, coherence);
    std::string head = choose(d, family == "songbird" ? "short-beak" : family == "raptor" ? "hooked" : "long-bill",
                              {"short-beak", "hooked", "long-bill"}, coherence);
    bool legs = d.chance(0.6);
    g.style = {{"family", family}, {"body", body}, {"head", head}, {"wings", wing}, {"tail", tail}, {"legs", legs}};
    float bl = body == "plump" ? d.uniform(0.30f, 0.36f) : d.uniform(0.40f, 0.48f);
    float bw = body == "plump" ? d.uniform(0.16f, 0.19f) : body == "stout" ? d.uniform(0.14f, 0.17f) : d.uniform(0.10f, 0.12f);
    add(g, "body", geometry::make_ellipsoid({0, 0, 0}, {bw, bw * (body == "slender" ? 0.85f : 0.95f), 0.5f * bl}, 3), body);
    float hr = d.uniform(0.06f, 0.08f);
    vec3 head_centre(0, 0.5f * bw, 0.5f * bl + 0.3f * hr);
    Mesh h = geometry::make_ellipsoid(head_centre, {hr, hr, hr * 1.2f}, 3);
    // The beak: a cone from inside the head's front, along +z (tilted down when hooked).
    float beak_length = head == "long-bill" ? 2.2f * hr : head == "hooked" ? 0.9f * hr : 0.7f * hr;
    float beak_radius = head == "long-bill" ? 0.22f * hr : 0.35f * hr;
    Mesh beak = geometry::make_revolution({{beak_radius, 0.0f}, {0.6f * beak_radius, 0.5f * beak_length}, {0.0f, beak_length}}, 16);
    float tilt = head == "hooked" ? 0.45f : head == "long-bill" ? 0.1f : 0.0f;
    geometry::apply(beak, glm::translate(glm::mat4(1.0f), head_centre + vec3(0, 0, 1.0f * hr)) *
                              glm::rotate(glm::mat4(1.0f), 0.5f * kPi + tilt, vec3(1, 0, 0)));
    geometry::append(h, beak);
    add(g, "head", h, head);
    float span = wing == "long" ? 0.55f : wing == "broad" ? 0.45f : 0.3f, chord = wing == "broad" ? 0.2f : wing == "long" ? 0.1f : 0.14f;
    Mesh right = planform({0.6f * bw, 0.2f * bw, 0.1f}, {0.6f * bw, 0.2f * bw, 0.1f - chord}, {span, 0.25f * bw, 0.02f},
                          {span, 0.25f * bw, 0.02f - 0.5f * chord}, 0.02f);
    add(g, "wings.right", right, wing);
    add(g, "wings.left", mirrored_x(right), wing);
    float tw = tail == "fan" ? 0.12f : 0.05f;
    Mesh t = planform({-0.04f, 0.0f, -0.45f * bl}, {-tw, 0.0f, -0.45f * bl - 0.18f}, {0.04f, 0.0f, -0.45f * bl}, {tw, 0.0f, -0.45f * bl - 0.18f}, 0.015f);
    add(g, "tail", t, tail);
    if (legs) {
        Mesh l = rod({0.04f, -0.85f * bw, 0.02f}, {0.04f, -0.85f * bw - 0.12f, 0.02f}, 0.01f);
        geometry::append(l, rod({-0.04f, -0.85f * bw, 0.02f}, {-0.04f, -0.85f * bw - 0.12f, 0.02f}, 0.01f));
        add(g, "legs", l, "perching");
    }
}

// ---- vases ------------------------------------------------------------------------------
void vase(GeneratedModel& g, Dice& d, double coherence) {
    static const std::vector<std::string> families = {"amphora", "bowl", "jug"};
    std::string family = families[size_t(d.pick(3))];
    std::string turning = choose(d, family == "bowl" ? "faceted" : "turned", {"turned", "faceted"}, coherence);
    std::string handles = choose(d, family == "amphora" ? "two" : family == "jug" ? "one" : "none", {"none", "one", "two"}, coherence);
    bool neck = family != "bowl" || d.chance(1.0 - coherence);
    g.style = {{"family", family}, {"body", turning}, {"handle", handles}, {"neck", neck}};
    int segments = turning == "faceted" ? 8 + 2 * d.pick(3) : 48;
    float H = family == "bowl" ? d.uniform(0.3f, 0.45f) : d.uniform(0.6f, 0.9f), Rmax = family == "bowl" ? d.uniform(0.3f, 0.4f) : d.uniform(0.18f, 0.28f);
    float base_h = 0.05f;
    std::vector<glm::vec2> body;
    for (int i = 0; i <= 32; ++i) {
        float t = float(i) / 32.0f;
        float r = Rmax * (0.55f + 0.45f * std::sin(kPi * (0.15f + 0.75f * t)));
        body.push_back({r, base_h + H * t});
    }
    add(g, "base", disc({0, 0.5f * base_h, 0}, body.front().x * 1.05f, base_h, segments), turning);
    add(g, "body", geometry::make_revolution(body, segments), turning);
    float top = base_h + H, rim = body.back().x;
    if (neck) {
        std::vector<glm::vec2> n;
        for (int i = 0; i <= 12; ++i) {
            float t = float(i) / 12.0f;
            n.push_back({rim * (0.75f + 0.35f * t * t), top + 0.18f * H * t});
        }
        add(g, "neck", geometry::make_revolution(n, segments), turning);
    }
    if (handles != "none") {
        float hr = 0.18f * H, tube = 0.018f;
        Mesh handle = geometry::make_torus(hr, tube, 32, 12);
        geometry::apply(handle, glm::rotate(glm::mat4(1.0f), 0.5f * kPi, vec3(1, 0, 0)));  // ring in the xy plane
        geometry::apply(handle, glm::translate(glm::mat4(1.0f), vec3(Rmax * 0.9f + 0.4f * hr, top - 0.3f * H, 0)));
        if (handles == "two") {
            add(g, "handle.right", handle, handles);
            add(g, "handle.left", mirrored_x(handle), handles);
        } else {
            add(g, "handle", handle, handles);
        }
    }
}

// ---- lamps ------------------------------------------------------------------------------
void lamp(GeneratedModel& g, Dice& d, double coherence) {
    static const std::vector<std::string> families = {"floor-cone", "desk-bell", "table-drum"};
    std::string family = families[size_t(d.pick(3))];
    std::string shade = choose(d, family == "floor-cone" ? "cone" : family == "desk-bell" ? "bell" : "cylinder", {"cone", "bell", "cylinder"}, coherence);
    std::string base = choose(d, family == "table-drum" ? "square" : "round", {"round", "square"}, coherence);
    // The pole follows the family as well: thin and straight under a floor cone, arched
    // (bending back, so the lamp stays mirror-symmetric) under a desk bell, a turned column
    // under a table drum.
    std::string pole = choose(d, family == "floor-cone" ? "thin" : family == "desk-bell" ? "arched" : "column", {"thin", "arched", "column"}, coherence);
    g.style = {{"family", family}, {"shade", shade}, {"base", base}, {"pole", pole}};
    float H = family == "floor-cone" ? d.uniform(1.4f, 1.7f) : d.uniform(0.4f, 0.6f);
    float br = family == "floor-cone" ? 0.18f : 0.12f;
    if (base == "round") add(g, "base", disc({0, 0.02f, 0}, br, 0.04f), base);
    else add(g, "base", box({-br, 0, -br}, {br, 0.05f, br}), base);
    if (pole == "thin") {
        add(g, "pole", rod({0, 0.04f, 0}, {0, H, 0}, 0.012f), pole);
    } else if (pole == "arched") {
        vec3 elbow(0, 0.55f * H, -0.12f);
        Mesh m = rod({0, 0.04f, 0}, elbow, 0.014f);
        geometry::append(m, rod(elbow, {0, H, 0}, 0.014f));
        add(g, "pole", m, pole);
    } else {
        std::vector<glm::vec2> turned;
        for (int i = 0; i <= 24; ++i) {
            float t = float(i) / 24.0f;
            turned.push_back({0.022f + 0.012f * std::pow(std::sin(3.0f * kPi * t), 2.0f), 0.04f + (H - 0.04f) * t});
        }
        add(g, "pole", geometry::make_revolution(turned, 24), pole);
    }
    float sr = family == "floor-cone" ? 0.22f : 0.15f, sh = family == "floor-cone" ? 0.3f : 0.2f;
    std::vector<glm::vec2> outer, profile;
    for (int i = 0; i <= 16; ++i) {
        float t = float(i) / 16.0f;
        float r = shade == "cone" ? sr * (1.0f - 0.55f * t) : shade == "bell" ? sr * (0.45f + 0.55f * std::pow(1.0f - t, 2.0f)) : sr * 0.85f;
        outer.push_back({r, H - 0.6f * sh + sh * t});
    }
    // A closed shell: up the outside, down the inside 1 cm in.
    for (const glm::vec2& p : outer) profile.push_back(p);
    for (auto it = outer.rbegin(); it != outer.rend(); ++it) profile.push_back({it->x - 0.01f, it->y});
    profile.push_back({outer.front().x, outer.front().y});
    add(g, "shade", geometry::make_revolution(profile, 40), shade);
}

}  // namespace

std::string label_of_node(const std::string& node_name) { return node_name.substr(0, node_name.find('.')); }

std::vector<std::pair<ObjectClass, int>> class_shares(int count) {
    // Chairs 30%, tables 20%, airplanes, vases and lamps 13% each, birds 11%.
    const std::pair<ObjectClass, double> shares[] = {{ObjectClass::Chair, 0.30}, {ObjectClass::Table, 0.20}, {ObjectClass::Airplane, 0.13},
                                                     {ObjectClass::Bird, 0.11},  {ObjectClass::Vase, 0.13},  {ObjectClass::Lamp, 0.13}};
    std::vector<std::pair<ObjectClass, int>> out;
    int given = 0;
    for (auto [c, s] : shares) {
        int n = std::max(1, int(std::lround(s * count)));
        out.push_back({c, n});
        given += n;
    }
    out[0].second += count - given;  // rounding goes to the chairs
    if (out[0].second < 1) out[0].second = 1;
    return out;
}

GeneratedModel generate_model(ObjectClass c, int index, const GeneratorParams& params) {
    Dice d(params.seed, c, index);
    GeneratedModel g;
    g.object_class = c;
    char name[64];
    std::snprintf(name, sizeof name, "generated/%s-%04d", class_name(c), index);
    g.name = name;
    switch (c) {
    case ObjectClass::Chair: chair(g, d, params.coherence); break;
    case ObjectClass::Table: table(g, d, params.coherence); break;
    case ObjectClass::Airplane: airplane(g, d, params.coherence); break;
    case ObjectClass::Bird: bird(g, d, params.coherence); break;
    case ObjectClass::Vase: vase(g, d, params.coherence); break;
    case ObjectClass::Lamp: lamp(g, d, params.coherence); break;
    }
    return g;
}

std::vector<GeneratedModel> generate_collection(const GeneratorParams& params) {
    std::vector<GeneratedModel> out;
    for (auto [c, n] : class_shares(params.count))
        for (int i = 0; i < n; ++i) out.push_back(generate_model(c, i, params));
    return out;
}

}  // namespace s2d::database
