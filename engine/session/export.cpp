#include "engine/session/export.h"

#include <stdexcept>

#include "engine/geometry/gltf_io.h"
#include "engine/geometry/mesh_io.h"
#include "engine/render/shaded_cpu.h"
#include "engine/session/line_drawing.h"

namespace s2d::session {

std::string part_node_name(const database::Database& db, const assembly::PlacedPart& part) {
    std::string name = part.label + ":" + db.models[part.source.model].name;
    if (part.mirror_of >= 0) name += ";mirror";
    return name;
}

void export_design(const std::filesystem::path& path, const database::Database& db, const assembly::Design& design) {
    if (design.parts.empty()) throw std::runtime_error(path.string() + ": the design has no parts to export");
    std::string ext = path.extension().string();
    if (ext == ".glb" || ext == ".gltf") {
        std::vector<geometry::NamedMesh> nodes;
        for (size_t i = 0; i < design.parts.size(); ++i) {
            const assembly::PlacedPart& p = design.parts[i];
            nlohmann::json extras = {{"label", p.label},
                                     {"source_model", db.models[p.source.model].name},
                                     {"source_part", p.source.part},
                                     {"design_part", i}};
            if (p.mirror_of >= 0) extras["mirror_of"] = p.mirror_of;
            nodes.push_back({part_node_name(db, p), p.mesh, extras});
        }
        geometry::write_gltf(path, nodes, {{"generator", "s2d"}, {"class", database::class_name(design.object_class)}});
    } else if (ext == ".obj") {
        geometry::Mesh all;
        for (const assembly::PlacedPart& p : design.parts) {
            geometry::Mesh m = p.mesh;
            m.face_groups.assign(m.faces.size(), 0);
            m.group_names = {part_node_name(db, p)};
            geometry::append(all, m);
        }
        geometry::write_obj(path, all);
    } else {
        throw std::runtime_error(path.string() + ": unknown export format '" + ext + "' (use .glb, .gltf or .obj)");
    }
}

render::ShadedPicture design_picture(const assembly::Design& design, const assembly::CanvasView& canvas,
                                     glm::vec3 centre) {
    render::ShadedPicture picture{{}, canvas.frame, centre, canvas.half_extent};
    for (const assembly::PlacedPart& p : design.parts)
        picture.meshes.push_back({&p.mesh, render::label_color(p.label)});
    return picture;
}

image::Image8 render_design_shaded(const assembly::Design& design, const assembly::CanvasView& canvas,
                                   render::ShadedPainter& painter) {
    return painter.paint_one(design_picture(design, canvas), canvas.size);
}

image::Image8 render_design_lines(const assembly::Design& design, const assembly::CanvasView& canvas) {
    geometry::Mesh all;
    for (const assembly::PlacedPart& p : design.parts) geometry::append(all, p.mesh);
    features::LineImage lines = canvas_line_drawing(all, canvas);
    image::Image8 out(canvas.size, canvas.size, 3, 255);
    for (int y = 0; y < canvas.size; ++y)
        for (int x = 0; x < canvas.size; ++x)
            if (lines.at(x, y))
                for (int c = 0; c < 3; ++c) out.at(x, y)[c] = 20;
    return out;
}

}  // namespace s2d::session
