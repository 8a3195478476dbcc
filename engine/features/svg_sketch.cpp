#include "engine/features/svg_sketch.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <fstream>
#include <optional>
#include <set>
#include <sstream>

#include <glm/glm.hpp>
#include <tinyxml2.h>

namespace s2d::features {
namespace {

constexpr size_t kMostPoints = 1'000'000;
constexpr std::uintmax_t kMostBytes = 64u << 20;

// A 2-D affine map: p' = m * (x, y, 1).
using Affine = glm::mat3;

glm::vec2 apply(const Affine& m, glm::vec2 p) {
    glm::vec3 q = m * glm::vec3(p, 1.0f);
    return {q.x, q.y};
}

// Reads SVG numbers: an optional sign, digits with at most one point, an optional exponent;
// whitespace and commas separate them, and a sign or a second point starts a new one.
class NumberReader {
public:
    NumberReader(std::string text, std::string where) : s_(std::move(text)), where_(std::move(where)) {}

    void skip_separators() {
        while (i_ < s_.size() && (std::isspace(static_cast<unsigned char>(s_[i_])) || s_[i_] == ',')) ++i_;
    }
    bool at_end() {
        skip_separators();
        return i_ >= s_.size();
    }
    bool at_number() {
        skip_separators();
        if (i_ >= s_.size()) return false;
        const char c = s_[i_];
        return std::isdigit(static_cast<unsigned char>(c)) || c == '-' || c == '+' || c == '.';
    }
    char peek() {
        skip_separators();
        return i_ < s_.size() ? s_[i_] : '\0';
    }
    char take() { return s_[i_++]; }
    size_t position() const { return i_; }

    float number() {
        skip_separators();
        const size_t start = i_;
        if (i_ < s_.size() && (s_[i_] == '-' || s_[i_] == '+')) ++i_;
        size_t digits = 0;
        while (i_ < s_.size() && std::isdigit(static_cast<unsigned char>(s_[i_]))) ++i_, ++digits;
        if (i_ < s_.size() && s_[i_] == '.') {
            ++i_;
            while (i_ < s_.size() && std::isdigit(static_cast<unsigned char>(s_[i_]))) ++i_, ++digits;
        }
        if (digits == 0) fail("a number expected at character " + std::to_string(start + 1));
        if (i_ < s_.size() && (s_[i_] == 'e' || s_[i_] == 'E')) {
            size_t e = i_ + 1;
            if (e < s_.size() && (s_[e] == '-' || s_[e] == '+')) ++e;
            if (e < s_.size() && std::isdigit(static_cast<unsigned char>(s_[e]))) {
                i_ = e;
                while (i_ < s_.size() && std::isdigit(static_cast<unsigned char>(s_[i_]))) ++i_;
            }
        }
        const double v = std::strtod(s_.substr(start, i_ - start).c_str(), nullptr);
        if (!std::isfinite(v) || std::abs(v) > 1e7)
            fail("the number '" + s_.substr(start, i_ - start) + "' is out of range");
        return float(v);
    }

    [[noreturn]] void fail(const std::string& what) const { throw SketchError(where_ + ": " + what); }

private:
    // A copy: callers pass attribute values (const char*), whose std::string temporary would not
    // outlive the constructor (AddressSanitizer found the reader reading it after its scope).
    std::string s_;
    std::string where_;
    size_t i_ = 0;
};

// x then y: two reads in order (a function's arguments are evaluated in no set order).
glm::vec2 point(NumberReader& r) {
    const float x = r.number();
    const float y = r.number();
    return {x, y};
}

Affine parse_transform(const std::string& text, const std::string& where) {
    Affine total(1.0f);
    size_t i = 0;
    while (true) {
        while (i < text.size() && (std::isspace(static_cast<unsigned char>(text[i])) || text[i] == ',')) ++i;
        if (i >= text.size()) break;
        size_t name_end = i;
        while (name_end < text.size() && std::isalpha(static_cast<unsigned char>(text[name_end]))) ++name_end;
        const std::string name = text.substr(i, name_end - i);
        const size_t open = text.find('(', name_end), close = text.find(')', name_end);
        if (name.empty() || open == std::string::npos || close == std::string::npos || close < open)
            throw SketchError(where + ": transform '" + text + "' is not a list of name(numbers)");
        const std::string args = text.substr(open + 1, close - open - 1);
        NumberReader r(args, where + ": transform " + name);
        std::vector<float> v;
        while (r.at_number()) v.push_back(r.number());
        if (!r.at_end()) r.fail("unexpected '" + std::string(1, r.peek()) + "'");
        Affine m(1.0f);
        auto need = [&](std::initializer_list<size_t> counts) {
            for (size_t c : counts)
                if (v.size() == c) return;
            throw SketchError(where + ": transform " + name + " takes another number of values than " +
                              std::to_string(v.size()));
        };
        if (name == "translate") {
            need({1, 2});
            m[2] = glm::vec3(v[0], v.size() > 1 ? v[1] : 0.0f, 1.0f);
        } else if (name == "scale") {
            need({1, 2});
            m[0][0] = v[0];
            m[1][1] = v.size() > 1 ? v[1] : v[0];
        } else if (name == "rotate") {
            need({1, 3});
            const float a = glm::radians(v[0]), c = std::cos(a), s = std::sin(a);
            Affine rot(1.0f);
            rot[0] = glm::vec3(c, s, 0.0f);
            rot[1] = glm::vec3(-s, c, 0.0f);
            if (v.size() == 3) {
                Affine to(1.0f), back(1.0f);
                to[2] = glm::vec3(v[1], v[2], 1.0f);
                back[2] = glm::vec3(-v[1], -v[2], 1.0f);
                m = to * rot * back;
            } else {
                m = rot;
            }
        } else if (name == "matrix") {
            need({6});
            m[0] = glm::vec3(v[0], v[1], 0.0f);
            m[1] = glm::vec3(v[2], v[3], 0.0f);
            m[2] = glm::vec3(v[4], v[5], 1.0f);
        } else {
            throw SketchError(where + ": transform '" + name +
                              "' is not supported (translate, scale, rotate, matrix are)");
        }
        total = total * m;
        i = close + 1;
    }
    return total;
}

struct Reader {
    std::string origin;
    Sketch sketch;
    glm::vec2 view_min{0.0f};
    size_t points = 0;

    void add_point(Stroke& s, glm::vec2 p, const Affine& m) {
        if (++points > kMostPoints) throw SketchError(origin + ": more than a million points");
        s.points.push_back(apply(m, p) - view_min);
    }
    void finish(Stroke& s) {
        if (!s.points.empty()) sketch.strokes.push_back(std::move(s));
        s = Stroke{};
    }

    // Curves become polylines of segments about 2 canvas units long (2 to 64 of them).
    static int segments(glm::vec2 a, glm::vec2 b, glm::vec2 c, glm::vec2 d) {
        const float len = glm::distance(a, b) + glm::distance(b, c) + glm::distance(c, d);
        return std::clamp(int(len / 2.0f), 2, 64);
    }

    // A cubic Bezier from `a` (already in the stroke, unless the stroke is empty) to `b`.
    void cubic(Stroke& s, glm::vec2 a, glm::vec2 c1, glm::vec2 c2, glm::vec2 b, const Affine& m) {
        if (s.points.empty()) add_point(s, a, m);
        const int n = segments(a, c1, c2, b);
        for (int k = 1; k <= n; ++k) {
            const float t = float(k) / float(n), u = 1.0f - t;
            add_point(s, u * u * u * a + 3.0f * u * u * t * c1 + 3.0f * u * t * t * c2 + t * t * t * b, m);
        }
    }

    void path(const std::string& d, const Affine& m, const std::string& where) {
        NumberReader r(d, where);
        Stroke s;
        glm::vec2 at(0.0f), start(0.0f);
        char command = 0;
        while (!r.at_end()) {
            if (!r.at_number()) {
                command = r.take();
                if (!std::strchr("MmLlHhVvCcQqZz", command))
                    r.fail(std::string("the path command '") + command +
                           "' is not supported (M L H V C Q Z are, absolute and relative)");
            } else if (command == 0) {
                r.fail("the path data starts with a number, not a command");
            }
            const bool rel = std::islower(static_cast<unsigned char>(command));
            const glm::vec2 base = rel ? at : glm::vec2(0.0f);
            switch (std::toupper(static_cast<unsigned char>(command))) {
                case 'M': {
                    finish(s);
                    glm::vec2 p = base + point(r);
                    at = start = p;
                    add_point(s, p, m);
                    command = rel ? 'l' : 'L';  // further pairs are lines
                    break;
                }
                case 'L': {
                    glm::vec2 p = base + point(r);
                    if (s.points.empty()) add_point(s, at, m);
                    add_point(s, p, m);
                    at = p;
                    break;
                }
                case 'H':
                case 'V': {
                    const float v = r.number();
                    glm::vec2 p = at;
                    if (std::toupper(static_cast<unsigned char>(command)) == 'H')
                        p.x = (rel ? at.x : 0.0f) + v;
                    else
                        p.y = (rel ? at.y : 0.0f) + v;
                    if (s.points.empty()) add_point(s, at, m);
                    add_point(s, p, m);
                    at = p;
                    break;
                }
                case 'C': {
                    glm::vec2 c1 = base + point(r);
                    glm::vec2 c2 = base + point(r);
                    glm::vec2 p = base + point(r);
                    cubic(s, at, c1, c2, p, m);
                    at = p;
                    break;
                }
                case 'Q': {
                    // A quadratic is the cubic with its control points two thirds of the way to the one control point.
                    glm::vec2 c = base + point(r);
                    glm::vec2 p = base + point(r);
                    cubic(s, at, at + (2.0f / 3.0f) * (c - at), p + (2.0f / 3.0f) * (c - p), p, m);
                    at = p;
                    break;
                }
                case 'Z': {
                    if (!s.points.empty()) add_point(s, start, m);
                    at = start;
                    command = 0;  // a number after Z is an error
                    if (r.at_number()) r.fail("numbers after Z");
                    break;
                }
            }
        }
        finish(s);
    }

    void points_element(const tinyxml2::XMLElement& e, const Affine& m, const std::string& where) {
        const char* pts = e.Attribute("points");
        if (!pts) throw SketchError(where + ": no 'points'");
        NumberReader r(pts, where);
        Stroke s;
        while (r.at_number()) {
            glm::vec2 p(r.number(), 0.0f);
            if (!r.at_number()) r.fail("an odd count of coordinates");
            p.y = r.number();
            add_point(s, p, m);
        }
        if (!r.at_end()) r.fail("unexpected '" + std::string(1, r.peek()) + "'");
        finish(s);
    }

    // `trail`: where the element sits ("svg > g 1 > path 3"); errors name it and its line.
    void element(const tinyxml2::XMLElement& e, Affine m, const std::string& trail) {
        const std::string where = trail + " (line " + std::to_string(e.GetLineNum()) + ")";
        if (const char* t = e.Attribute("transform")) m = m * parse_transform(t, where);
        std::string name = e.Name();
        if (const size_t colon = name.find(':'); colon != std::string::npos) name = name.substr(colon + 1);
        static const std::set<std::string> ignored = {"title", "desc", "metadata", "defs", "style"};
        static const std::set<std::string> refused = {"rect", "circle", "ellipse", "polygon", "text", "image", "use"};
        if (ignored.count(name)) return;
        if (refused.count(name))
            throw SketchError(where + ": <" + name + "> is not a stroke (path, line and polyline are read)");
        if (name == "path") {
            const char* d = e.Attribute("d");
            if (!d) throw SketchError(where + ": a path without 'd'");
            path(d, m, where);
            return;
        }
        if (name == "polyline") {
            points_element(e, m, where);
            return;
        }
        if (name == "line") {
            Stroke s;
            add_point(s, {e.FloatAttribute("x1"), e.FloatAttribute("y1")}, m);
            add_point(s, {e.FloatAttribute("x2"), e.FloatAttribute("y2")}, m);
            finish(s);
            return;
        }
        if (name != "g" && name != "svg") throw SketchError(where + ": <" + name + "> is not an SVG element s2d reads");
        int k = 0;
        for (const tinyxml2::XMLElement* c = e.FirstChildElement(); c; c = c->NextSiblingElement(), ++k)
            element(*c, m, trail + " > " + c->Name() + " " + std::to_string(k + 1));
    }
};

float length_attribute(const tinyxml2::XMLElement& e, const char* name, const std::string& origin) {
    const char* v = e.Attribute(name);
    if (!v) return 0.0f;
    char* end = nullptr;
    const double x = std::strtod(v, &end);
    if (end == v || !(std::strcmp(end, "") == 0 || std::strcmp(end, "px") == 0) || !std::isfinite(x) || x <= 0.0 ||
        x > 1e6)
        throw SketchError(origin + ": the svg's " + name + " '" + v + "' is not a positive length in pixels");
    return float(x);
}

}  // namespace

Sketch parse_svg_sketch(const std::string& text, const std::string& origin) {
    tinyxml2::XMLDocument doc;
    if (doc.Parse(text.c_str(), text.size()) != tinyxml2::XML_SUCCESS)
        throw SketchError(origin + ": not XML (" + std::string(doc.ErrorStr() ? doc.ErrorStr() : "unreadable") + ")");
    const tinyxml2::XMLElement* root = doc.RootElement();
    std::string root_name = root ? root->Name() : "";
    if (const size_t colon = root_name.find(':'); colon != std::string::npos) root_name = root_name.substr(colon + 1);
    if (root_name != "svg") throw SketchError(origin + ": the root element is <" + root_name + ">, not <svg>");
    Reader reader{origin, {}, glm::vec2(0.0f), 0};
    glm::vec2 size(length_attribute(*root, "width", origin), length_attribute(*root, "height", origin));
    if (const char* vb = root->Attribute("viewBox")) {
        NumberReader r(vb, origin + ": viewBox");
        float v[4];
        for (float& x : v) x = r.number();
        if (!r.at_end() || !(v[2] > 0.0f) || !(v[3] > 0.0f))
            r.fail("expected min-x min-y width height, width and height positive");
        reader.view_min = {v[0], v[1]};
        size = {v[2], v[3]};
    }
    if (!(size.x > 0.0f) || !(size.y > 0.0f))
        throw SketchError(origin + ": the svg has neither a viewBox nor a width and height");
    reader.sketch.canvas_width = std::max(1, int(std::lround(size.x)));
    reader.sketch.canvas_height = std::max(1, int(std::lround(size.y)));
    reader.element(*root, Affine(1.0f), origin + ": svg");
    return reader.sketch;
}

Sketch read_svg_sketch(const std::filesystem::path& path) {
    std::error_code ec;
    const std::uintmax_t bytes = std::filesystem::file_size(path, ec);
    if (ec) throw SketchError(path.string() + ": cannot be read (" + ec.message() + ")");
    if (bytes > kMostBytes)
        throw SketchError(path.string() + ": " + std::to_string(bytes) +
                          " bytes, more than an SVG sketch may have (64 MiB)");
    std::ifstream in(path, std::ios::binary);
    if (!in) throw SketchError(path.string() + ": cannot be opened");
    std::ostringstream text;
    text << in.rdbuf();
    return parse_svg_sketch(text.str(), path.string());
}

}  // namespace s2d::features
