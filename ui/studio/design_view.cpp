#include "ui/studio/design_view.h"

#include <algorithm>
#include <cmath>

#include "engine/assembly/assemble.h"
#include "engine/assembly/fit.h"
#include "engine/session/gallery.h"
#include "engine/session/session.h"

namespace s2d::studio {

DesignView::DesignView(TextureSet& textures, render::ShadedRendererGpu& renderer)
    : panel_(textures, renderer, session::kCanvasSize, 1, 1) {}

std::optional<glm::vec2> DesignView::handle_mouse(const ImGuiIO& io, bool hovered, float side,
                                                  const session::SessionState& state) {
    const bool moved = io.MouseDelta.x != 0.0f || io.MouseDelta.y != 0.0f;
    if (hovered && io.MouseWheel != 0.0f)
        zoom_ = std::clamp(zoom_ * std::pow(1.1f, io.MouseWheel), 0.5f, 4.0f), dirty_ = true;
    if (hovered && ImGui::IsMouseClicked(0)) orbiting_ = true;
    if (hovered && (io.MouseDown[1] || io.MouseDown[2]) && moved) {
        const float units_per_pixel = 2.0f * assembly::CanvasView{}.half_extent / zoom_ / side;
        pan_ += glm::vec2(-io.MouseDelta.x, io.MouseDelta.y) * units_per_pixel;
        dirty_ = true;
    }
    if (orbiting_ && io.MouseDown[0] && moved)
        orbit_ += glm::vec2(io.MouseDelta.x, io.MouseDelta.y) * 0.4f, dirty_ = true;
    if (!orbiting_ || io.MouseDown[0]) return std::nullopt;
    orbiting_ = false;
    if (orbit_ == glm::vec2(0.0f)) return std::nullopt;
    const float azimuth = std::fmod(state.azimuth + orbit_.x + 360.0f, 360.0f);
    const float elevation = std::clamp(state.elevation + orbit_.y, -89.0f, 89.0f);
    orbit_ = glm::vec2(0.0f);
    return glm::vec2(std::round(azimuth), std::round(elevation));
}

void DesignView::hover(const database::Database& db, const session::SessionState& state, std::optional<size_t> entry,
                       std::optional<size_t> replace_target) {
    if (entry == preview_entry_) return;
    preview_entry_ = entry;
    preview_.reset();
    dirty_ = true;
    // The hover was seen when the panel was drawn; a click in the same frame (run first) may
    // have replaced the list since, with fewer entries.
    const session::Gallery gallery = session::gallery_of(db, state, SIZE_MAX);
    if (!entry || *entry >= gallery.entries.size()) return;
    const assembly::CanvasView canvas = session::canvas_of(state);
    preview_ = state.design;
    std::optional<assembly::Rect> rect =
        gallery.candidates ? assembly::sketch_rect(state.sketch, canvas) : std::nullopt;
    if (replace_target && gallery.candidates) {  // as the replace step will do it
        if (!rect) rect = assembly::projected_rect(state.design.parts[*replace_target].mesh, canvas);
        assembly::remove_part(*preview_, *replace_target);
    }
    preview_first_new_ = preview_->parts.size();
    const retrieval::PartRef p = gallery.entries[*entry].ref;
    assembly::add_part(*preview_, db.models, {p.model, p.part}, canvas, rect);
}

void DesignView::prepare(const session::SessionState& state, bool outlines) {
    if (!dirty_) return;
    dirty_ = false;
    assembly::CanvasView view = assembly::canvas_view(
        state.azimuth + orbit_.x, std::clamp(state.elevation + orbit_.y, -89.0f, 89.0f), session::kCanvasSize);
    view.half_extent /= zoom_;
    const assembly::Design& d = preview_ ? *preview_ : state.design;
    const glm::vec3 centre = pan_.x * view.frame.right + pan_.y * view.frame.up;
    // session::render_design_shaded's picture, drawn with Vulkan in this frame.
    render::ShadedPicture picture{{}, view.frame, centre, view.half_extent, outlines};
    for (size_t i = 0; i < d.parts.size(); ++i) {
        glm::vec3 colour = render::label_color(d.parts[i].label);
        if (preview_ && i >= preview_first_new_) colour = glm::mix(colour, glm::vec3(1.0f, 0.86f, 0.35f), 0.6f);
        picture.meshes.push_back({&d.parts[i].mesh, colour});
    }
    pictures_ = {std::move(picture)};
}

void DesignView::record(VkCommandBuffer commands) {
    // The meshes the picture references live until it is recorded.
    if (pictures_) panel_.draw(commands, *pictures_), pictures_.reset();
}

void DesignView::after_frame() {
    if (pictures_) pictures_.reset(), dirty_ = true;
}

}  // namespace s2d::studio
