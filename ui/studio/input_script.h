#pragma once
// Scripted input for the studio: synthetic mouse and keyboard events played into the real
// window, frame by frame, so a design made by hand becomes a test. File format:
//   {"format": "s2d-studio-input", "version": 1, "events": [...]}
// Events:
//   {"click": "WIDGET"}              press and release the left button over a named widget
//                                    (class:chair, label:back, candidate:0, suggestion:0, undo,
//                                    redo, clear, export, save, eraser, help)
//   {"draw": [[x, y], ...]}          a stroke on the canvas, canvas pixels (480 square), one
//                                    point per frame with the button held
//   {"timed_strokes": {"strokes": [[[x, y], ...], ...], "point_ms": 2, "gap_ms": 30}}
//                                    strokes on the canvas in real time, whatever the frame
//                                    rate: a thread sends each point point_ms after the last and
//                                    each stroke gap_ms after the last one's release, as a
//                                    person's mouse would; the next event waits for the last
//   {"hover": "WIDGET"}              the mouse over a named widget for 10 frames, no button
//   {"drag_design": [dx, dy]}        orbit the design view by dragging in the design panel
//   {"key": "ctrl+z"}                a keyboard shortcut (see the help panel)
//   {"wait": "gallery"}              until the gallery shows candidates and no retrieval is running
//   {"wait_frames": N}
//   {"screenshot": "NAME"}           the next frame as OUT/NAME.png
//   {"resize": [w, h]}, {"minimize": true}, {"restore": true}
//   {"quit": true}
#include <filesystem>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

namespace s2d::studio {

struct InputEvent {
    enum class Kind {
        Click,
        Hover,
        Draw,
        TimedStrokes,
        DragDesign,
        Key,
        Wait,
        WaitFrames,
        Screenshot,
        Resize,
        Minimize,
        Restore,
        Quit
    } kind;
    std::string name;                             // widget, key, wait condition, screenshot name
    std::vector<glm::vec2> points;                // draw
    std::vector<std::vector<glm::vec2>> strokes;  // timed_strokes
    int point_ms = 0, gap_ms = 0;                 // timed_strokes
    glm::vec2 delta{0.0f};                        // drag_design
    glm::ivec2 size{0};                           // resize
    int frames = 0;                               // wait_frames
};

// Throws std::runtime_error naming the file and the event at fault.
std::vector<InputEvent> read_input_script(const std::filesystem::path& path);

}  // namespace s2d::studio
