#pragma once
// What a person takes away from a design: glTF 2.0 (.glb or .gltf) with one named node per
// part, the label and source model in its name and extras; OBJ with one group per part; and
// pictures, shaded with parts coloured by label or as a line drawing.
#include <filesystem>
#include <string>

#include "engine/database/store.h"
#include "engine/assembly/canvas.h"
#include "engine/assembly/design.h"
#include "engine/image/png.h"
#include "engine/render/shaded_painter.h"

namespace s2d::session {

// "back:generated/chair-0003" (";mirror" added for a part R3 placed).
std::string part_node_name(const database::Database& db, const assembly::PlacedPart& part);

// By extension: .glb, .gltf or .obj. Throws naming the file when it cannot be written or the
// design is empty.
void export_design(const std::filesystem::path& path, const database::Database& db, const assembly::Design& design);

// The design from `canvas`'s view with the canvas's framing, so pictures of successive steps line up.
// `centre`: the point shown in the middle (the studio pans by moving it).
render::ShadedPicture design_picture(const assembly::Design& design, const assembly::CanvasView& canvas,
                                     glm::vec3 centre = glm::vec3(0.0f));
image::Image8 render_design_shaded(const assembly::Design& design, const assembly::CanvasView& canvas,
                                   render::ShadedPainter& painter = render::cpu_painter());
image::Image8 render_design_lines(const assembly::Design& design, const assembly::CanvasView& canvas);

}  // namespace s2d::session
