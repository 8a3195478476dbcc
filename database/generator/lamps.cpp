// Lamps. Families from lighting typology, sizes from manufacturers' ranges:
//   floor      a weighted disc base, a thin pole 1.4-1.8 m, a drum shade 0.35-0.5 m across
//   arc        a heavy base, a tall arched pole reaching forward, a dome shade hanging from it
//   desk       an articulated arm lamp (Anglepoise Type 75: two arms of about 0.3 m on a domed
//              base, a bell head about 0.15 m across) pointing forward and down
//   table      an urn under an empire (cone) shade or a ginger jar under a drum, on a short
//              stem (0.45-0.7 m in all)
// Shades are shells open at the bottom and (drum, cone) at the top too, hung on a spider whose
// hub takes the pole. +y up, the lamp faces +z; parts: shade, pole, base.
#include <cmath>
#include <map>
#include <numbers>

#include "database/generator/classes.h"
#include "engine/geometry/curves.h"

namespace s2d::database::shapes {
namespace {

// An upright shade whose bottom rim is at y = 0, `r` across at the bottom, `h` tall.
Mesh upright_shade(const std::string& v, float r, float h) {
    using namespace geometry;
    std::vector<vec2> outer;
    if (v == "drum")
        outer = {{r, 0.0f}, {r, h}};
    else if (v == "cone")
        outer = {{r, 0.0f}, {0.6f * r, h}};
    else
        outer =
            catmull_rom(std::vector<vec2>{{r, 0.0f}, {0.78f * r, 0.25f * h}, {0.55f * r, 0.75f * h}, {0.45f * r, h}},
                        16);  // "bell"
    if (v == "drum" || v == "cone") {
        std::vector<vec2> dense;
        for (int i = 0; i <= 8; ++i) dense.push_back(glm::mix(outer[0], outer[1], float(i) / 8.0f));
        outer = dense;
    }
    Mesh shell = make_shell_of_revolution(outer, 0.006f, 44);
    // The spider: a hub on the axis at the top, three arms out to the rim's inside.
    float top_r = outer.back().x - 0.006f, y = 0.9f * h;
    std::vector<Mesh> parts{shell, make_slab(circle_section(0.02f, 16), y - 0.012f, y + 0.012f, 0.004f, 2, 2)};
    for (int k = 0; k < 3; ++k) {
        float a = 2.0f * kPi * float(k) / 3.0f + 0.5f * kPi;
        parts.push_back(
            tube({{0.0f, y, 0.0f}, {(top_r + 0.003f) * std::cos(a), y + 0.08f * h, (top_r + 0.003f) * std::sin(a)}},
                 0.003f, 6));
    }
    return joined(parts);
}

// A dome head (desk and arc lamps): a bell open at the bottom, closed at the top, with a
// socket collar; built upright, `r` across.
Mesh dome_head(float r, float h) {
    using namespace geometry;
    std::vector<vec2> outer = catmull_rom(
        std::vector<vec2>{{r, 0.0f}, {0.9f * r, 0.3f * h}, {0.5f * r, 0.8f * h}, {0.22f * r, h}, {0.0f, 1.02f * h}},
        20);
    // make_shell_of_revolution closes a profile that starts on the axis: build the dome upside
    // down as a bowl (its profile reversed and mirrored in height), then turn it back over.
    std::reverse(outer.begin(), outer.end());
    for (vec2& p : outer) p.y = 1.02f * h - p.y;
    Mesh shell = make_shell_of_revolution(outer, 0.004f, 48);
    for (vec3& p : shell.positions) p.y = 1.02f * h - p.y;
    geometry::orient_outward(shell);
    Mesh collar = make_slab(circle_section(0.3f * r, 20), h * 0.95f, h * 1.2f, 0.005f, 2, 2);
    return joined({shell, collar});
}

Mesh base_mesh(const std::string& v, float r) {
    using namespace geometry;
    if (v == "square") return make_rounded_box({-r, 0.0f, -r}, {r, 0.05f, r}, 0.012f, 3);
    if (v == "domed") {
        std::vector<vec2> c = catmull_rom(
            std::vector<vec2>{
                {0.0f, 0.0f}, {r, 0.0f}, {0.98f * r, 0.02f}, {0.6f * r, 0.06f}, {0.2f * r, 0.08f}, {0.0f, 0.085f}},
            24);
        c.front().x = c.back().x = 0.0f;
        Mesh m = make_revolution(c, 48);
        orient_outward(m);
        return m;
    }
    if (v == "urn" || v == "ginger-jar") {
        // A table lamp's ceramic body: r is its greatest radius, height about 2.6 r.
        float H = 2.6f * r;
        std::vector<vec2> c =
            v == "urn"
                ? std::vector<vec2>{{0.0f, 0.0f},   {0.55f * r, 0.0f},     {0.5f * r, 0.1f * H}, {0.9f * r, 0.4f * H},
                                    {r, 0.62f * H}, {0.55f * r, 0.9f * H}, {0.25f * r, H},       {0.0f, H}}
                : std::vector<vec2>{{0.0f, 0.0f},  {0.65f * r, 0.0f},     {0.95f * r, 0.3f * H},
                                    {r, 0.6f * H}, {0.7f * r, 0.88f * H}, {0.35f * r, H},
                                    {0.0f, H}};
        std::vector<vec2> p = catmull_rom(c, 40);
        p.front().x = p.back().x = 0.0f;
        Mesh m = make_revolution(p, 56);
        orient_outward(m);
        return m;
    }
    return make_slab(circle_section(r, 56), 0.0f, 0.035f, 0.012f, 3, 4);  // "disc"
}

float base_top(const std::string& v, float r) {
    if (v == "square") return 0.05f;
    if (v == "domed") return 0.085f;
    if (v == "urn" || v == "ginger-jar") return 2.6f * r;
    return 0.035f;
}

}  // namespace

void lamp(GeneratedModel& g, Dice& d, double coherence) {
    static const std::vector<std::string> families = {"floor", "arc", "desk", "table"};
    const std::string family = d.one_of(families);
    struct Typical {
        const char *shade, *pole, *base;
    };
    static const std::map<std::string, Typical> typical = {{"floor", {"drum", "straight", "disc"}},
                                                           {"arc", {"dome", "arched", "square"}},
                                                           {"desk", {"dome", "articulated", "domed"}},
                                                           {"table", {"drum", "stem", "urn"}}};
    const Typical& ty = typical.at(family);
    // A table lamp's shade goes with its body: an empire cone on an urn, a drum on a ginger jar.
    std::string base_default = family == "table" && d.chance(0.5) ? "ginger-jar" : ty.base;
    std::string base = choose(d, base_default, {"disc", "square", "domed", "urn", "ginger-jar"}, coherence);
    std::string shade_default = family == "table" ? (base == "urn"          ? "cone"
                                                     : base == "ginger-jar" ? "drum"
                                                                            : "bell")
                                                  : ty.shade;
    std::string shade = choose(d, shade_default, {"drum", "cone", "bell", "dome"}, coherence);
    std::string pole = choose(d, ty.pole, {"straight", "arched", "articulated", "stem"}, coherence);
    g.style = {{"family", family}, {"shade", shade}, {"pole", pole}, {"base", base}};

    using namespace geometry;
    // The base, then the pole from its top to where the shade hangs, then the shade.
    const bool tall = pole == "straight" || pole == "arched";
    float base_r = base == "urn" || base == "ginger-jar" ? d.uniform(0.08f, 0.12f)
                   : tall                                ? d.uniform(0.14f, 0.19f)
                                                         : d.uniform(0.08f, 0.11f);
    add(g, "base", base_mesh(base, base_r), base);
    const float y0 = base_top(base, base_r) - 0.004f;
    vec3 hang;           // where the shade's hub (or a head's collar) is
    vec3 aim(0, -1, 0);  // a head's axis, from the collar towards the opening
    if (pole == "straight" || pole == "stem") {
        float top = pole == "straight" ? d.uniform(1.3f, 1.7f) : y0 + d.uniform(0.15f, 0.3f);
        Mesh m = turned_between(
            {0, y0, 0}, {0, top, 0}, pole == "straight" ? 0.012f : 0.014f,
            [](float t) { return 1.0f + 0.5f * bump(t, 0.02f, 0.03f) + 0.4f * bump(t, 0.5f, 0.02f); }, 40, 14);
        add(g, "pole", m, pole);
        hang = {0.0f, top, 0.0f};
    } else if (pole == "arched") {
        float hgt = d.uniform(1.7f, 2.0f), reach = d.uniform(1.0f, 1.4f);
        std::vector<vec3> arc = bezier({0, y0, -0.02f}, {0, 0.9f * hgt, -0.25f * reach}, {0, 1.25f * hgt, 0.6f * reach},
                                       {0, 0.82f * hgt, reach}, 48);
        add(g, "pole", tube(arc, 0.014f, 12), pole);
        hang = arc.back() - vec3(0.0f, 0.01f, 0.0f);
    } else {
        // Two arms in the yz plane with knuckle joints, leaning back then reaching forward.
        float a1 = d.uniform(0.28f, 0.34f), a2 = d.uniform(0.28f, 0.34f);
        float lean = d.uniform(0.2f, 0.45f),
              reach = d.uniform(0.05f, 0.4f);  // the lower arm leans back, the upper reaches forward
        vec3 p0(0, y0 + 0.02f, 0),
            p1 = p0 + a1 * vec3(0, std::cos(lean), -std::sin(lean)),
            p2 = p1 + a2 * vec3(0, std::cos(0.5f * kPi + reach), std::sin(0.5f * kPi + reach) * 1.0f);
        std::vector<Mesh> parts;
        for (float x : {-0.012f, 0.012f}) {
            parts.push_back(tube({p0 + vec3(x, 0, 0), p1 + vec3(x, 0, 0)}, 0.005f, 8));
            parts.push_back(tube({p1 + vec3(x, 0, 0), p2 + vec3(x, 0, 0)}, 0.005f, 8));
        }
        for (vec3 j : {p0, p1, p2})
            parts.push_back(turned_between(
                j - vec3(0.02f, 0, 0), j + vec3(0.02f, 0, 0), 0.014f, [](float) { return 1.0f; }, 2, 14));
        // The balancing springs beside the lower arm.
        parts.push_back(
            tube({p0 + vec3(0.03f, 0.03f, 0.02f), glm::mix(p0, p1, 0.7f) + vec3(0.03f, 0.0f, 0.02f)}, 0.006f, 8));
        parts.push_back(
            tube({p0 + vec3(0.03f, 0.0f, 0.0f), p0 + vec3(0.0f, 0.03f, 0.02f) + vec3(0.03f, 0.0f, 0.0f)}, 0.004f, 6));
        parts.push_back(
            tube({p0 + vec3(-0.03f, 0.03f, 0.02f), glm::mix(p0, p1, 0.7f) + vec3(-0.03f, 0.0f, 0.02f)}, 0.006f, 8));
        parts.push_back(
            tube({p0 + vec3(-0.03f, 0.0f, 0.0f), p0 + vec3(0.0f, 0.03f, 0.02f) + vec3(-0.03f, 0.0f, 0.0f)}, 0.004f, 6));
        add(g, "pole", joined(parts), pole);
        hang = p2;
        aim = glm::normalize(vec3(0.0f, -1.0f, 0.8f));
    }
    // The shade: upright ones hang round the hub; a dome (or a shade on an arm) is a head
    // turned along `aim`, its collar at the hang point.
    const bool head = shade == "dome" || pole == "articulated" || pole == "arched";
    if (head) {
        float r = pole == "articulated" ? d.uniform(0.07f, 0.09f) : d.uniform(0.14f, 0.2f),
              h = (shade == "dome" ? 1.1f : 0.9f) * r;
        Mesh m = shade == "dome" ? dome_head(r, h) : upright_shade(shade, r, h);
        // Built opening down: the dome's collar (an upright shade's hub) goes onto the hang
        // point, and its -y onto `aim`.
        m = translated(m, vec3(0.0f, -(shade == "dome" ? 1.1f : 0.9f) * h, 0.0f));
        m = stood_between(m, hang, hang - aim);
        add(g, "shade", m, shade);
    } else {
        float r = pole == "straight" ? d.uniform(0.18f, 0.25f) : d.uniform(0.14f, 0.2f),
              h = (shade == "drum" ? 0.75f : 0.85f) * r * (pole == "straight" ? 1.4f : 1.2f);
        Mesh m = upright_shade(shade, r, h);
        // The hub sits at 0.9 h: put it on the pole's top.
        add(g, "shade", translated(m, hang - vec3(0.0f, 0.9f * h, 0.0f) + vec3(0.0f, 0.01f, 0.0f)), shade);
    }
}

}  // namespace s2d::database::shapes
