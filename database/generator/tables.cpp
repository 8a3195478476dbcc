// Tables. Families from furniture typology (dimensions from Neufert, Architects' Data):
//   dining     rectangular or square top on four square tapered legs joined by an apron
//   farmhouse  a rectangular top on four turned legs joined by an apron
//   pedestal   round top on a turned column standing on three or four curved feet
//   trestle    a long plank top on two trestle ends joined by a stretcher beam
//   coffee     a low oval or rounded top on four splayed, tapered round legs
//   desk       a deep rectangular top on two panel ends and a modesty panel
// Dining and desk tops 0.72-0.76 m high, coffee tables 0.38-0.46 m; tops 25-50 mm thick; a
// four-seat top about 0.9-1.2 m, a six-seat one 1.6-2.0 m by 0.8-1.0 m; round tops 0.8-1.2 m.
#include <cmath>
#include <map>
#include <numbers>

#include "database/generator/classes.h"

namespace s2d::database::shapes {
namespace {

struct TableFrame {
    float w, dp;  // top's extent in x and z
    float h, t;   // top's underside height and thickness
    bool round;   // a round or oval top: legs stand on an ellipse inside it
};

float turned_table_leg(float t) {
    return 0.55f + 0.25f * t + 0.45f * bump(t, 0.45f, 0.16f) - 0.12f * bump(t, 0.72f, 0.03f) +
           0.3f * std::pow(std::max(0.0f, t - 0.82f) / 0.18f, 0.3f) * 0.6f;
}
float column(float t) {
    return 0.6f + 0.35f * bump(t, 0.2f, 0.12f) + 0.1f * bump(t, 0.5f, 0.3f) - 0.1f * bump(t, 0.35f, 0.03f) +
           0.5f * bump(t, 1.0f, 0.05f);
}

Mesh top_mesh(const std::string& v, const TableFrame& f) {
    using namespace geometry;
    const float bevel = 0.45f * f.t;
    if (v == "round") return make_slab(circle_section(0.5f * f.w, 64), f.h, f.h + f.t, bevel, 3, 2);
    if (v == "oval")
        return make_slab(superellipse_section(0.5f * f.w, 0.5f * f.dp, 2.4f, 64), f.h, f.h + f.t, bevel, 3, 2);
    if (v == "plank")
        return make_slab(rounded_rect_section(0.5f * f.w, 0.5f * f.dp, 0.02f, 4), f.h, f.h + f.t, 0.25f * f.t, 3, 2);
    // "rectangular": slightly rounded corners and a rounded edge.
    return make_slab(rounded_rect_section(0.5f * f.w, 0.5f * f.dp, 0.035f, 5), f.h, f.h + f.t, bevel, 3, 2);
}

Mesh legs_mesh(const std::string& v, const TableFrame& f, Dice& d) {
    using namespace geometry;
    std::vector<Mesh> parts;
    if (v == "tapered" || v == "turned") {
        // Legs inside the top's edge, an apron between them just under it.
        float ix = f.round ? 0.3f * f.w : 0.5f * f.w - 0.08f, iz = f.round ? 0.3f * f.dp : 0.5f * f.dp - 0.08f;
        float side = v == "turned" ? 0.035f : 0.03f;
        for (float sx : {-1.0f, 1.0f})
            for (float sz : {-1.0f, 1.0f}) {
                vec3 top(sx * ix, f.h + 0.004f, sz * iz), foot(sx * ix, 0.0f, sz * iz);
                if (v == "turned")
                    parts.push_back(turned_between(foot, top, side, turned_table_leg, 36, 16));
                else
                    parts.push_back(square_rod(top, foot, side, side, 0.006f, 0.55f));
            }
        float ya = f.h - 0.09f;
        parts.push_back(make_rounded_box({-ix, ya, iz - 0.012f}, {ix, f.h + 0.004f, iz + 0.012f}, 0.004f, 1));
        parts.push_back(make_rounded_box({-ix, ya, -iz - 0.012f}, {ix, f.h + 0.004f, -iz + 0.012f}, 0.004f, 1));
        for (float x : {-ix, ix})
            parts.push_back(make_rounded_box({x - 0.012f, ya, -iz}, {x + 0.012f, f.h + 0.004f, iz}, 0.004f, 1));
        return joined(parts);
    }
    if (v == "pedestal") {
        float r = 0.045f + 0.02f * d.uniform(0.0f, 1.0f);
        parts.push_back(turned_between({0, 0.05f, 0}, {0, f.h + 0.004f, 0}, r, column, 48, 24));
        // A cleat plate under the top.
        parts.push_back(make_slab(circle_section(0.18f, 32), f.h - 0.025f, f.h + 0.004f, 0.008f, 2, 2));
        int feet = 3 + d.pick(2);
        for (int i = 0; i < feet; ++i) {
            float a = 2.0f * kPi * float(i) / float(feet) + (feet == 4 ? 0.25f * kPi : 0.5f * kPi);
            vec3 dir(std::cos(a), 0.0f, std::sin(a));
            float reach = 0.5f * std::min(f.w, f.dp) * 0.75f;
            // A cabriole-like foot: out from the column's base, curving down to the floor.
            std::vector<vec3> foot =
                bezier(vec3(0, 0.16f, 0), dir * (0.45f * reach) + vec3(0, 0.15f, 0),
                       dir * (0.8f * reach) + vec3(0, 0.02f, 0), dir * reach + vec3(0, 0.015f, 0), 20);
            parts.push_back(sweep(foot, rounded_rect_section(0.02f, 0.04f, 0.012f, 3),
                                  {.scale = [](float t) { return vec2(1.0f, 1.0f - 0.5f * t); }}, {0, 1, 0}));
        }
        return joined(parts);
    }
    if (v == "trestle") {
        float x = 0.5f * f.w - 0.18f, zf = 0.5f * f.dp - 0.06f;
        for (float sx : {-1.0f, 1.0f}) {
            // Foot, upright, and the cleat under the top.
            parts.push_back(make_rounded_box({sx * x - 0.04f, 0.0f, -zf}, {sx * x + 0.04f, 0.07f, zf}, 0.02f, 3));
            parts.push_back(
                make_rounded_box({sx * x - 0.03f, 0.06f, -0.09f}, {sx * x + 0.03f, f.h - 0.04f, 0.09f}, 0.012f, 2));
            parts.push_back(make_rounded_box({sx * x - 0.035f, f.h - 0.05f, -zf + 0.05f},
                                             {sx * x + 0.035f, f.h + 0.004f, zf - 0.05f}, 0.012f, 2));
        }
        parts.push_back(make_rounded_box({-x, 0.22f, -0.025f}, {x, 0.3f, 0.025f}, 0.01f, 2));
        return joined(parts);
    }
    if (v == "splayed") {
        float ix = f.round ? 0.32f * f.w : 0.5f * f.w - 0.1f, iz = f.round ? 0.32f * f.dp : 0.5f * f.dp - 0.08f;
        for (float sx : {-1.0f, 1.0f})
            for (float sz : {-1.0f, 1.0f})
                parts.push_back(turned_between(
                    {sx * (ix + 0.06f), 0.0f, sz * (iz + 0.04f)}, {sx * ix, f.h + 0.004f, sz * iz}, 0.022f,
                    [](float t) { return 0.45f + 0.55f * t; }, 8, 14));
        return joined(parts);
    }
    // "panel": two end panels, a modesty panel between them at the back.
    float x = 0.5f * f.w - 0.03f;
    for (float sx : {-1.0f, 1.0f})
        parts.push_back(make_rounded_box({sx * x - 0.018f, 0.0f, -0.5f * f.dp + 0.03f},
                                         {sx * x + 0.018f, f.h + 0.004f, 0.5f * f.dp - 0.03f}, 0.008f, 2));
    parts.push_back(
        make_rounded_box({-x, 0.3f, -0.5f * f.dp + 0.06f}, {x, f.h + 0.004f, -0.5f * f.dp + 0.08f}, 0.004f, 1));
    return joined(parts);
}

}  // namespace

void table(GeneratedModel& g, Dice& d, double coherence) {
    static const std::vector<std::string> families = {"dining", "farmhouse", "pedestal", "trestle", "coffee", "desk"};
    const std::string family = d.one_of(families);
    static const std::map<std::string, std::pair<const char*, const char*>> typical = {
        {"dining", {"rectangular", "tapered"}}, {"farmhouse", {"rectangular", "turned"}},
        {"pedestal", {"round", "pedestal"}},    {"trestle", {"plank", "trestle"}},
        {"coffee", {"oval", "splayed"}},        {"desk", {"rectangular", "panel"}}};
    auto [top_default, legs_default] = typical.at(family);
    std::string legs =
        choose(d, legs_default, {"tapered", "turned", "pedestal", "trestle", "splayed", "panel"}, coherence);
    std::string top = choose(d, top_default, {"rectangular", "round", "oval", "plank"}, coherence);
    g.style = {{"family", family}, {"top", top}, {"legs", legs}};

    TableFrame f{};
    f.t = top == "plank" ? d.uniform(0.045f, 0.06f) : d.uniform(0.025f, 0.045f);
    float height = family == "coffee" ? d.uniform(0.38f, 0.46f) : d.uniform(0.72f, 0.76f);
    f.h = height - f.t;
    if (top == "round")
        f.w = f.dp = family == "coffee" ? d.uniform(0.7f, 0.9f) : d.uniform(0.8f, 1.2f);
    else if (family == "trestle" || top == "plank")
        f.w = d.uniform(1.6f, 2.2f), f.dp = d.uniform(0.8f, 0.95f);
    else if (family == "coffee")
        f.w = d.uniform(1.0f, 1.3f), f.dp = d.uniform(0.55f, 0.7f);
    else if (family == "desk")
        f.w = d.uniform(1.2f, 1.6f), f.dp = d.uniform(0.6f, 0.8f);
    else if (d.chance(0.35))
        f.w = f.dp = d.uniform(0.85f, 1.0f);
    else
        f.w = d.uniform(1.2f, 1.8f), f.dp = d.uniform(0.8f, 0.95f);
    f.round = top == "round" || top == "oval";
    add(g, "top", top_mesh(top, f), top);
    add(g, "legs", legs_mesh(legs, f, d), legs);
}

}  // namespace s2d::database::shapes
