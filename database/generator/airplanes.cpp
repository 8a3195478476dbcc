// Airplanes. Families and their proportions from published type data:
//   airliner    Boeing 737-800 / A320: length 38-40 m, span 34-36 m, fuselage 3.8-4.0 m, wings
//               swept 25-30 deg, taper 0.25-0.3, low, podded turbofans on pylons, swept tail
//   turboprop   ATR 72 / Dash 8: length 27-33 m, span 27-28 m, straight high wing of taper
//               about 0.5, nacelles on the wing with propellers, a tall fin
//   bizjet      Learjet 45 to Gulfstream G650: length 17-30 m, span about 0.85-1.0 x length,
//               swept low wing, two turbofans on the rear fuselage, T-tail
//   fighter     F-16 / Mirage 2000 / F-15: length 14-19 m, span 9-13 m, delta or cropped delta
//               wing, pointed radome, bubble canopy, single or twin canted fins, engines inside
//   glider      ASK 21 / 18 m class: span 15-20 m, length 7-8.5 m, aspect ratio near 20, pod
//               and boom fuselage with a canopy, T-tail, no engine
// +z is the nose, +y up; parts: fuselage, wings, horizontal_tail, vertical_tail, engines.
#include <cmath>
#include <map>
#include <numbers>

#include "database/generator/classes.h"

namespace s2d::database::shapes {
namespace {

float deg(float d) { return d * kPi / 180.0f; }

struct Fuselage {
    float L, R;        // length and radius of the cylindrical part
    float nose, tail;  // shares of the length in the nose and the tail cone
    float upsweep;     // how far the tail's centre line rises, in radii
    float canopy;      // a canopy bump's height in radii (0: none)
    float canopy_at;   // where along the length (0 nose, 1 tail) it peaks
    bool pod;          // a glider's pod and boom
    // Radius at s (0 the nose, 1 the tail) and the centre line's height.
    float radius(float s) const {
        if (pod) {
            if (s < 0.28f) return R * std::sqrt(std::max(0.0f, 1.0f - std::pow(1.0f - s / 0.28f, 2.0f)));
            float u = std::min(1.0f, (s - 0.28f) / 0.3f);
            return R * (1.0f - 0.78f * (3.0f * u * u - 2.0f * u * u * u)) *
                   (s > 0.97f ? std::sqrt(std::max(0.0f, (1.0f - s) / 0.03f)) * 0.8f + 0.2f : 1.0f);
        }
        if (s < nose) return R * std::pow(std::max(0.0f, 1.0f - std::pow(1.0f - s / nose, 2.0f)), 0.5f);
        if (s > 1.0f - tail) {
            float u = (s - (1.0f - tail)) / tail;
            return R * (1.0f - 0.85f * u * u * (1.5f - 0.5f * u));
        }
        return R;
    }
    float centre_y(float s) const {
        if (s <= 1.0f - tail) return 0.0f;
        float u = (s - (1.0f - tail)) / tail;
        return upsweep * R * u * u;
    }
    float z(float s) const { return 0.5f * L - L * s; }
};

Mesh fuselage_mesh(const Fuselage& f) {
    std::vector<geometry::Ring> rings;
    const int stations = 48, around = 28;
    for (int i = 0; i <= stations; ++i) {
        float s = 0.5f * (1.0f - std::cos(kPi * float(i) / float(stations)));  // denser at nose and tail
        float r = i == 0 ? 0.0f : f.radius(s), yc = f.centre_y(s);
        geometry::Ring ring;
        for (int k = 0; k < around; ++k) {
            float a = 2.0f * kPi * float(k) / float(around);
            float up = std::max(0.0f, std::sin(a));
            // The canopy grows with the section, so the nose still closes to a point.
            float canopy = f.canopy > 0.0f ? f.canopy * r * std::pow(up, 6.0f) * bump(s, f.canopy_at, 0.07f) : 0.0f;
            ring.push_back({r * std::cos(a), yc + r * 0.98f * std::sin(a) + canopy, f.z(s)});
        }
        rings.push_back(std::move(ring));
    }
    return geometry::loft(rings, 2);
}

// A lifting surface: airfoil sections from the root station to the tip, chord along -z from
// the leading edge, thickness along the surface's normal.
struct Surface {
    vec3 root_le;                              // leading edge at the root
    float span;                                // root to tip along the surface
    float root_chord, taper, sweep, dihedral;  // sweep of the leading edge and dihedral, radians
    float thickness;                           // thickness ratio at the root (thinner towards the tip)
    bool vertical;                             // a fin: span along +y, thickness along x
    float cant = 0.0f;                         // a fin leaning outward (radians about z)
};

Mesh surface_mesh(const Surface& s) {
    std::vector<geometry::Ring> rings;
    const int stations = 12;
    for (int i = 0; i <= stations + 1; ++i) {
        bool cap = i == stations + 1;  // a rounded tip: one more, shorter and thinner, section
        float u = cap ? 1.0f : float(i) / float(stations);
        float chord = s.root_chord * (1.0f + (s.taper - 1.0f) * u) * (cap ? 0.8f : 1.0f);
        float t = s.thickness * (1.0f - 0.3f * u) * (cap ? 0.3f : 1.0f);
        float along = s.span * u + (cap ? 0.015f * s.span : 0.0f);
        geometry::Section foil = geometry::airfoil_section(chord, t, 24);
        float le = -along * std::tan(s.sweep) - (cap ? 0.1f * chord : 0.0f);
        geometry::Ring ring;
        for (vec2 p : foil) {
            vec3 q;
            if (s.vertical) {
                q = {p.y, along, le - p.x};
                float c = std::cos(s.cant), sn = std::sin(s.cant);
                q = {c * q.x + sn * q.y, -sn * q.x + c * q.y, q.z};
            } else {
                q = {along * std::cos(s.dihedral), along * std::sin(s.dihedral) + p.y, le - p.x};
            }
            ring.push_back(s.root_le + q);
        }
        rings.push_back(std::move(ring));
    }
    return geometry::loft(rings, 1);
}

// The leading edge's point and the lower surface's height at a distance `along` out.
vec3 leading_edge_at(const Surface& s, float along) {
    return s.root_le + vec3(along * std::cos(s.dihedral), along * std::sin(s.dihedral), -along * std::tan(s.sweep));
}
float chord_at(const Surface& s, float along) { return s.root_chord * (1.0f + (s.taper - 1.0f) * along / s.span); }

// A turbofan: a nacelle open at both ends round a fan with its spinner and an exhaust cone.
Mesh turbofan(vec3 front, float length, float r) {
    std::vector<vec2> outer;
    for (int i = 0; i <= 10; ++i) {
        float t = float(i) / 10.0f;
        outer.push_back(
            {r * (0.86f + 0.14f * std::sin(kPi * std::min(1.0f, 0.25f + 0.9f * t)) - 0.18f * t * t), length * t});
    }
    Mesh nacelle =
        stood_between(geometry::make_shell_of_revolution(outer, 0.08f * r, 32), front, front - vec3(0, 0, length));
    std::vector<vec2> core;
    for (int i = 0; i <= 16; ++i) {
        float t = float(i) / 16.0f;
        float rr = t < 0.15f  ? 0.72f * r * std::sqrt(t / 0.15f)
                   : t < 0.8f ? 0.72f * r * (1.0f - 0.25f * (t - 0.15f) / 0.65f)
                              : 0.54f * r * (1.0f - (t - 0.8f) / 0.2f);
        core.push_back({rr, length * 1.1f * t});
    }
    core.front().x = 0.0f;
    core.back().x = 0.0f;
    Mesh spinner = stood_between(geometry::make_revolution(core, 24), front - vec3(0, 0, 0.1f * length),
                                 front - vec3(0, 0, 1.2f * length));
    geometry::orient_outward(spinner);
    return joined({nacelle, spinner});
}

// A pylon: a thin vertical plate of airfoil section from `top` down to `bottom`, `chord` long.
Mesh pylon(vec3 top, vec3 bottom, float chord) {
    Surface s{top + vec3(0, 0, 0.0f), glm::distance(top, bottom), chord, 0.9f, deg(-10.0f), 0.0f, 0.12f, true};
    s.root_le = bottom;
    return surface_mesh(s);
}

}  // namespace

void airplane(GeneratedModel& g, Dice& d, double coherence) {
    static const std::vector<std::string> families = {"airliner", "turboprop", "bizjet", "fighter", "glider"};
    const std::string family = d.one_of(families);
    struct Typical {
        const char *fuselage, *wings, *tail, *engines;
    };
    static const std::map<std::string, Typical> typical = {
        {"airliner", {"airliner", "swept", "swept", "podded"}},
        {"turboprop", {"airliner", "straight", "straight", "turboprop"}},
        {"bizjet", {"bizjet", "swept", "t-tail", "aft"}},
        {"fighter", {"fighter", "delta", "twin", "none"}},
        {"glider", {"glider", "glider", "t-tail", "none"}}};
    const Typical& ty = typical.at(family);
    std::string fus = choose(d, ty.fuselage, {"airliner", "bizjet", "fighter", "glider"}, coherence);
    std::string wing = choose(d, ty.wings, {"swept", "straight", "delta", "glider"}, coherence);
    std::string tail = choose(d, ty.tail, {"swept", "straight", "t-tail", "twin"}, coherence);
    std::string engines = choose(d, ty.engines, {"podded", "turboprop", "aft", "none"}, coherence);
    g.style = {{"family", family}, {"fuselage", fus}, {"wings", wing}, {"tail", tail}, {"engines", engines}};

    Fuselage f{};
    if (fus == "airliner")
        f = {d.uniform(30.0f, 40.0f), d.uniform(1.6f, 2.0f), 0.09f, 0.26f, 0.75f, 0.0f, 0.0f, false};
    else if (fus == "bizjet")
        f = {d.uniform(18.0f, 28.0f), d.uniform(1.0f, 1.3f), 0.14f, 0.32f, 0.7f, 0.25f, 0.08f, false};
    else if (fus == "fighter")
        f = {d.uniform(14.0f, 19.0f), d.uniform(0.75f, 0.95f), 0.3f, 0.18f, 0.25f, 0.75f, 0.22f, false};
    else
        f = {d.uniform(7.0f, 8.5f), d.uniform(0.36f, 0.42f), 0.2f, 0.0f, 0.0f, 0.9f, 0.14f, true};
    add(g, "fuselage", fuselage_mesh(f), fus);

    // Wings: where they sit and their planform.
    const float s_wing = fus == "fighter" ? 0.42f : fus == "glider" ? 0.28f : 0.4f;
    Surface w{};
    w.vertical = false;
    if (wing == "swept")
        w = {{0, -0.45f * f.R, 0},         0.5f * f.L * d.uniform(0.85f, 1.0f), 0.0f,  d.uniform(0.24f, 0.32f),
             deg(d.uniform(26.0f, 33.0f)), deg(d.uniform(4.0f, 7.0f)),          0.13f, false};
    else if (wing == "straight")
        w = {{0, 0.72f * f.R, 0},        0.5f * f.L * d.uniform(0.9f, 1.05f), 0.0f,  d.uniform(0.5f, 0.65f),
             deg(d.uniform(1.0f, 4.0f)), deg(d.uniform(0.0f, 3.0f)),          0.15f, false};
    else if (wing == "delta")
        w = {{0, -0.1f * f.R, 0},          0.5f * f.L * d.uniform(0.55f, 0.7f), 0.0f,  d.uniform(0.1f, 0.25f),
             deg(d.uniform(45.0f, 58.0f)), deg(d.uniform(-2.0f, 0.0f)),         0.06f, false};
    else
        w = {{0, 0.45f * f.R, 0},         0.5f * f.L * d.uniform(2.0f, 2.4f), 0.0f,  d.uniform(0.35f, 0.5f),
             deg(d.uniform(-1.5f, 1.0f)), deg(d.uniform(2.0f, 4.0f)),         0.15f, false};
    float aspect = wing == "glider"     ? d.uniform(18.0f, 24.0f)
                   : wing == "delta"    ? d.uniform(2.2f, 3.0f)
                   : wing == "straight" ? d.uniform(10.0f, 12.0f)
                                        : d.uniform(8.0f, 10.0f);
    float full_span = 2.0f * w.span;
    w.root_chord = 2.0f * full_span / (aspect * (1.0f + w.taper));  // area = span^2 / aspect
    w.root_le.x = 0.3f * f.R;
    w.span -= w.root_le.x;
    w.root_le.z = f.z(s_wing) + (wing == "delta" ? 0.5f * w.root_chord : 0.35f * w.root_chord);
    w.root_le.y = f.centre_y(s_wing) + w.root_le.y;
    add_mirrored_pair(g, "wings", surface_mesh(w), wing);

    // The fin (or twin fins), then the horizontal tail on the fuselage or on the fin's top.
    bool twin = tail == "twin";
    const float s_tail = fus == "glider" ? 0.88f : 0.86f;
    const float fin_height = fus == "glider"    ? 1.3f
                             : fus == "fighter" ? 3.2f * f.R * (twin ? 1.0f : 1.2f)
                                                : d.uniform(2.6f, 3.4f) * f.R;
    Surface fin{};
    fin.vertical = true;
    fin.root_chord = fus == "glider" ? 1.0f : fus == "fighter" ? 0.22f * f.L : 0.16f * f.L;
    fin.taper = tail == "t-tail" ? 0.75f : d.uniform(0.35f, 0.5f);
    fin.sweep = deg(tail == "straight" ? d.uniform(20.0f, 30.0f) : d.uniform(35.0f, 45.0f));
    fin.thickness = 0.1f;
    fin.span = fin_height;
    float fin_s = s_tail - (fus == "glider" ? 0.0f : 0.02f);
    fin.root_le = {0.0f, f.centre_y(fin_s) + 0.6f * f.radius(fin_s), f.z(fin_s) + 0.55f * fin.root_chord};
    if (twin) {
        fin.span *= 0.75f;
        fin.cant = deg(20.0f);
        fin.root_le.x = 0.75f * f.R;
        fin.root_le.y = f.centre_y(fin_s) + 0.2f * f.R;
        add_mirrored_pair(g, "vertical_tail", surface_mesh(fin), tail);
    } else {
        add(g, "vertical_tail", surface_mesh(fin), tail);
    }

    Surface stab{};
    stab.vertical = false;
    stab.thickness = 0.1f;
    stab.taper = d.uniform(0.35f, 0.55f);
    bool on_fin = tail == "t-tail";
    float stab_span = on_fin ? 0.32f * full_span * (fus == "glider" ? 0.55f : 1.0f)
                             : 0.36f * full_span * (wing == "glider" ? 0.3f : 1.0f);
    stab_span = std::clamp(stab_span, 1.2f * f.R, 0.45f * f.L);
    stab.span = 0.5f * stab_span;
    stab.root_chord = on_fin ? 0.8f * fin.root_chord * fin.taper + 0.2f * fin.root_chord : 0.75f * fin.root_chord;
    stab.sweep = deg(tail == "straight" || tail == "t-tail" ? d.uniform(5.0f, 20.0f) : d.uniform(28.0f, 38.0f));
    stab.dihedral = deg(on_fin ? -2.0f : tail == "twin" ? -3.0f : d.uniform(3.0f, 7.0f));
    if (on_fin) {
        vec3 top_le = fin.root_le + vec3(0.0f, fin.span, -fin.span * std::tan(fin.sweep));
        stab.root_le = top_le - vec3(0.0f, 0.02f * fin.root_chord, 0.0f);
    } else {
        float s_stab = s_tail + 0.02f;
        stab.root_le = {0.3f * f.radius(s_stab), f.centre_y(s_stab), f.z(s_stab) + 0.5f * stab.root_chord};
        stab.span -= stab.root_le.x;
    }
    add_mirrored_pair(g, "horizontal_tail", surface_mesh(stab), tail);

    if (engines == "podded") {
        // Under the wing on pylons, one a side (two on the larger ones).
        bool four = f.L > 37.0f && d.chance(0.4);
        std::vector<Mesh> pods;
        float rn = 0.42f * f.R, len = 2.6f * rn * 1.6f;
        for (float at : four ? std::vector<float>{0.28f, 0.55f} : std::vector<float>{0.34f}) {
            float along = at * w.span;
            vec3 le = leading_edge_at(w, along);
            vec3 front = le + vec3(0.0f, -0.06f * chord_at(w, along) - 1.25f * rn, 0.55f * len);
            pods.push_back(turbofan(front, len, rn));
            pods.push_back(pylon(le + vec3(0.0f, 0.0f, -0.3f * chord_at(w, along)),
                                 front + vec3(0.0f, 0.9f * rn, -0.15f * len), 0.6f * len));
        }
        add_mirrored_pair(g, "engines", joined(pods), engines);
    } else if (engines == "turboprop") {
        std::vector<Mesh> parts;
        float along = 0.3f * w.span, c = chord_at(w, along);
        vec3 le = leading_edge_at(w, along);
        float rn = 0.38f * f.R;
        std::vector<vec2> nac;
        for (int i = 0; i <= 20; ++i) {
            float t = float(i) / 20.0f;
            nac.push_back({rn * (t < 0.12f ? std::sqrt(t / 0.12f) : 1.0f - 0.75f * std::pow((t - 0.12f) / 0.88f, 2.0f)),
                           (1.3f * c + 0.6f * rn) * t});
        }
        nac.front().x = 0.0f;
        nac.back().x = 0.0f;
        vec3 nose = le + vec3(0.0f, -0.2f * rn, 0.9f * rn + 0.4f * c);
        Mesh nacelle = stood_between(geometry::make_revolution(nac, 24), nose, nose - vec3(0, 0, 1.0f));
        geometry::orient_outward(nacelle);
        parts.push_back(nacelle);
        // The propeller: blades round the spinner in the plane just ahead of the nacelle.
        int blades = 4 + d.pick(3);
        float prop = 1.3f * (0.5f * f.R + rn);
        for (int k = 0; k < blades; ++k) {
            float a = 2.0f * kPi * (float(k) + 0.25f) / float(blades);
            vec3 dir(std::cos(a), std::sin(a), 0.0f);
            vec3 hub = nose - vec3(0.0f, 0.0f, 0.25f * rn);
            parts.push_back(geometry::sweep(
                {hub + 0.3f * rn * dir, hub + 0.5f * prop * dir, hub + prop * dir},
                geometry::ellipse_section(0.16f * rn, 0.03f * rn, 10),
                {.scale = [](float t) { return vec2(1.0f + 0.6f * bump(t, 0.35f, 0.3f) - 0.5f * t, 1.0f - 0.5f * t); },
                 .twist = [](float t) { return 0.9f - 0.6f * t; }},
                {0, 0, 1}));
        }
        add_mirrored_pair(g, "engines", joined(parts), engines);
    } else if (engines == "aft") {
        float rn = 0.5f * f.R, len = 3.2f * rn;
        float s_eng = 0.72f;
        vec3 front(f.radius(s_eng) + 1.05f * rn, f.centre_y(s_eng) + 0.35f * f.R, f.z(s_eng) + 0.5f * len);
        Mesh pod = turbofan(front, len, rn);
        Surface stub{{0.5f * f.radius(s_eng), front.y, front.z - 0.4f * len},
                     front.x - 0.5f * f.radius(s_eng) - 0.85f * rn,
                     0.55f * len,
                     0.9f,
                     deg(10.0f),
                     0.0f,
                     0.1f,
                     false};
        add_mirrored_pair(g, "engines", joined({pod, surface_mesh(stub)}), engines);
    }
}

}  // namespace s2d::database::shapes
