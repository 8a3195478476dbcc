#include "ui/studio/input_script.h"

#include <stdexcept>

#include "engine/io/json_file.h"

namespace s2d::studio {

std::vector<InputEvent> read_input_script(const std::filesystem::path& path) {
    nlohmann::json j = io::read_json_file(path);
    if (!j.is_object() || j.value("format", "") != "s2d-studio-input")
        throw std::runtime_error(path.string() + ": not a studio input script (\"format\": \"s2d-studio-input\")");
    if (!j.contains("events") || !j["events"].is_array())
        throw std::runtime_error(path.string() + ": has no \"events\" array");
    std::vector<InputEvent> out;
    for (size_t i = 0; i < j["events"].size(); ++i) {
        const nlohmann::json& e = j["events"][i];
        auto fail = [&](const std::string& why) {
            return std::runtime_error(path.string() + ": event " + std::to_string(i + 1) + ": " + why);
        };
        if (!e.is_object() || e.empty()) throw fail("must be an object with one key");
        InputEvent ev{};
        if (e.contains("click")) {
            ev.kind = InputEvent::Kind::Click;
            ev.name = e["click"].get<std::string>();
        } else if (e.contains("hover")) {
            ev.kind = InputEvent::Kind::Hover;
            ev.name = e["hover"].get<std::string>();
        } else if (e.contains("draw")) {
            ev.kind = InputEvent::Kind::Draw;
            for (const auto& p : e["draw"]) {
                if (!p.is_array() || p.size() != 2 || !p[0].is_number() || !p[1].is_number())
                    throw fail("draw points must be [x, y]");
                ev.points.push_back({p[0].get<float>(), p[1].get<float>()});
            }
            if (ev.points.size() < 2) throw fail("a stroke needs two points or more");
        } else if (e.contains("timed_strokes")) {
            ev.kind = InputEvent::Kind::TimedStrokes;
            const nlohmann::json& t = e["timed_strokes"];
            if (!t.is_object() || !t.contains("strokes") || !t["strokes"].is_array())
                throw fail("timed_strokes needs \"strokes\": [[[x, y], ...], ...]");
            for (const auto& stroke : t["strokes"]) {
                std::vector<glm::vec2>& points = ev.strokes.emplace_back();
                if (!stroke.is_array()) throw fail("each timed stroke is a list of [x, y]");
                for (const auto& p : stroke) {
                    if (!p.is_array() || p.size() != 2 || !p[0].is_number() || !p[1].is_number())
                        throw fail("stroke points must be [x, y]");
                    points.push_back({p[0].get<float>(), p[1].get<float>()});
                }
                if (points.size() < 2) throw fail("a stroke needs two points or more");
            }
            ev.point_ms = t.value("point_ms", 2);
            ev.gap_ms = t.value("gap_ms", 30);
            if (ev.point_ms < 0 || ev.point_ms > 1000 || ev.gap_ms < 0 || ev.gap_ms > 10000)
                throw fail("point_ms and gap_ms must lie within 0..1000 and 0..10000");
        } else if (e.contains("drag_design")) {
            ev.kind = InputEvent::Kind::DragDesign;
            ev.delta = {e["drag_design"].at(0).get<float>(), e["drag_design"].at(1).get<float>()};
        } else if (e.contains("key")) {
            ev.kind = InputEvent::Kind::Key;
            ev.name = e["key"].get<std::string>();
        } else if (e.contains("wait")) {
            ev.kind = InputEvent::Kind::Wait;
            ev.name = e["wait"].get<std::string>();
            if (ev.name != "gallery") throw fail("can wait for \"gallery\" only");
        } else if (e.contains("wait_frames")) {
            ev.kind = InputEvent::Kind::WaitFrames;
            ev.frames = e["wait_frames"].get<int>();
        } else if (e.contains("screenshot")) {
            ev.kind = InputEvent::Kind::Screenshot;
            ev.name = e["screenshot"].get<std::string>();
        } else if (e.contains("resize")) {
            ev.kind = InputEvent::Kind::Resize;
            ev.size = {e["resize"].at(0).get<int>(), e["resize"].at(1).get<int>()};
            if (ev.size.x < 64 || ev.size.y < 64) throw fail("resize to at least 64 x 64");
        } else if (e.contains("minimize")) {
            ev.kind = InputEvent::Kind::Minimize;
        } else if (e.contains("restore")) {
            ev.kind = InputEvent::Kind::Restore;
        } else if (e.contains("quit")) {
            ev.kind = InputEvent::Kind::Quit;
        } else {
            throw fail("unknown event " + e.begin().key());
        }
        out.push_back(std::move(ev));
    }
    return out;
}

}  // namespace s2d::studio
