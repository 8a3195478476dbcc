#pragma once
// The gallery's thumbnails: each entry of session::gallery_of (candidates or suggestions) shaded
// from the canvas's view into its tile of an atlas, drawn again only when the list changes.
#include <optional>
#include <vector>

#include "engine/database/store.h"
#include "engine/render/shaded_gpu.h"
#include "engine/session/session_state.h"
#include "ui/studio/shaded_panel.h"

namespace s2d::studio {

class GalleryView {
public:
    static constexpr int kThumb = 112;  // pixels square
    static constexpr size_t kEntries = 12;

    GalleryView(TextureSet& textures, render::ShadedRendererGpu& renderer);

    ShownImage tile(size_t i) const { return panel_.tile(i); }
    void mark_dirty() { dirty_ = true; }
    bool dirty() const { return dirty_; }

    // Before the frame is recorded: the thumbnails, if the list changed. True when it drew them.
    bool prepare(const database::Database& db, const session::SessionState& state, bool outlines);
    void record(VkCommandBuffer commands);
    void after_frame();

private:
    static constexpr int kColumns = 4;  // of the atlas
    ShadedPanel panel_;
    std::optional<std::vector<render::ShadedPicture>> pictures_;
    bool dirty_ = true;
};

}  // namespace s2d::studio
