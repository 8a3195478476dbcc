#pragma once
// Free-hand strokes as the studio records them and session files store them, and their
// rasterisation into a line image.
//
// File format (JSON):
//   {"format": "s2d-strokes", "version": 1, "canvas": [width, height],
//    "strokes": [{"points": [[x, y], ...], "pressure": [p, ...]}, ...]}
// Coordinates are canvas pixels, origin top left, y down; "pressure" is optional (0..1).
#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <nlohmann/json_fwd.hpp>

#include "engine/features/line_image.h"

namespace s2d::features {

struct Stroke {
    std::vector<glm::vec2> points;
    std::vector<float> pressure;  // empty, or one per point
};

struct Sketch {
    int canvas_width = 320;
    int canvas_height = 320;
    std::vector<Stroke> strokes;
};

class SketchError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

inline constexpr int kStrokeFormatVersion = 1;

// Reads and checks a stroke file; the error names the file and the stroke and point at fault
// (NaN or infinite coordinates, a stroke without points, coordinates absurdly far outside the
// canvas, a newer format version).
Sketch read_sketch(const std::filesystem::path& path);
// Parses the same format from text; `origin` names the source in errors.
Sketch parse_sketch(const std::string& text, const std::string& origin);
std::string sketch_to_json(const Sketch& sketch);

// Coordinates farther than this many canvas sizes outside the canvas are no drawing but a
// broken file or step.
inline constexpr float kStrokeReachFactor = 10.0f;

// One stroke, {"points": [[x, y], ...], "pressure": [p, ...]}, as stroke files and session
// steps both hold it; `limit`: the largest |coordinate| taken. The error names the point at
// fault (not finite, not [x, y], absurdly far) relative to the stroke.
Stroke parse_stroke(const nlohmann::json& stroke, float limit);

// Throws SketchError when the sketch has no points at all.
void check_not_empty(const Sketch& sketch, const std::string& origin);

struct RasterParams {
    float line_width_px = 2.0f;
};

// Sets the pixels within `radius` of the segment a-b (a round-capped thick line) to `colour`,
// in a width x height picture of `channels` bytes a pixel; only the first min(channels, 3)
// bytes of each pixel are set. The one segment rasteriser: line images and the studio's
// canvas both draw with it.
void stamp_segment(uint8_t* pixels, int width, int height, int channels, glm::vec2 a, glm::vec2 b, float radius,
                   const uint8_t* colour);

// Draws every stroke as a chain of round-capped segments onto a canvas-sized line image.
LineImage rasterize(const Sketch& sketch, const RasterParams& params = {});

// Draws the strokes after mapping them by `scale` and `offset` onto a width x height image.
LineImage rasterize_mapped(const Sketch& sketch, int width, int height, float scale, glm::vec2 offset,
                           const RasterParams& params = {});

}  // namespace s2d::features
