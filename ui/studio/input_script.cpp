#include "ui/studio/input_script.h"

#include <stdexcept>

#include "engine/io/json_file.h"

namespace s2d::studio {

std::vector<InputEvent> read_input_script(const std::filesystem::path& path) {
    nlohmann::json j = io::read_json_file(path);
    if (!j.is_object() || j.value("format", "") != "s2d-studio-input")
        throw std::runtime_error(path.string() + ": not a studio input script (\"format\": \"s2d-studio-input\")");
    if (!j.contains("events") || !j["events"].is_array()) throw std::runtime_error(path.string() + ": has no \"events\" array");
    std::vector<InputEvent> out;
    for (size_t i = 0; i < j["events"].size(); ++i) {
        const nlohmann::json& e = j["events"][i];
        auto fail = [&](const std::string& why) { return std::runtime_error(path.string() + ": event " + std::to_string(i + 1) + ": " + why); };
        if (!e.is_object() || e.empty()) throw fail("must be an object with one key");
        InputEvent ev{};
        if (e.contains("click")) {
            ev.kind = InputEvent::Kind::Click;
            ev.name = e["click"].get<std::string>();
        } else if (e.contains("draw")) {
            ev.kind = InputEvent::Kind::Draw;
            for (const auto& p : e["draw"]) {
                if (!p.is_array() || p.size() != 2 || !p[0].is_number() || !p[1].is_number()) throw fail("draw points must be [x, y]");
                ev.points.push_back({p[0].get<float>(), p[1].get<float>()});
            }
            if (ev.points.size() < 2) throw fail("a stroke needs two points or more");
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
