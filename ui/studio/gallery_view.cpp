#include "ui/studio/gallery_view.h"

#include "engine/session/gallery.h"
#include "engine/session/session.h"

namespace s2d::studio {

GalleryView::GalleryView(TextureSet& textures, render::ShadedRendererGpu& renderer)
    : panel_(textures, renderer, kThumb, kColumns, int((kEntries + kColumns - 1) / kColumns)) {}

bool GalleryView::prepare(const database::Database& db, const session::SessionState& state, bool outlines) {
    if (!dirty_) return false;
    dirty_ = false;
    const contours::ViewFrame frame = session::canvas_of(state).frame;
    pictures_.emplace();
    for (const session::GalleryEntry& e : session::gallery_of(db, state, kEntries).entries) {
        pictures_->push_back(render::shaded_framing({{&e.part->mesh, render::label_color(e.part->label)}}, frame));
        pictures_->back().outlines = outlines;
    }
    return true;
}

void GalleryView::record(VkCommandBuffer commands) {
    if (pictures_) panel_.draw(commands, *pictures_), pictures_.reset();
}

void GalleryView::after_frame() {
    if (pictures_) pictures_.reset(), dirty_ = true;
}

}  // namespace s2d::studio
