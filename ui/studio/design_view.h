#pragma once
// The design panel: the design shaded from the session's view, orbited by a left drag (the
// session's view follows when the drag ends, so the canvas turns with it), zoomed by the wheel
// and panned by a right or middle drag (the panel's own view only). Hovering a gallery entry
// shows it assembled into the design, in light gold, without changing the session.
#include <optional>
#include <vector>

#include <glm/glm.hpp>
#include <imgui.h>

#include "engine/assembly/design.h"
#include "engine/database/store.h"
#include "engine/render/shaded_gpu.h"
#include "engine/session/session_state.h"
#include "ui/studio/shaded_panel.h"

namespace s2d::studio {

class DesignView {
public:
    DesignView(TextureSet& textures, render::ShadedRendererGpu& renderer);

    ShownImage image() const { return panel_.tile(0); }
    // The mouse over the panel's image this frame (`hovered`), `side` pixels square. Returns
    // the session's new view (azimuth, elevation) when an orbit ends.
    std::optional<glm::vec2> handle_mouse(const ImGuiIO& io, bool hovered, float side,
                                          const session::SessionState& state);
    bool orbiting() const { return orbiting_; }

    // The gallery entry under the mouse (none: no preview), placed as choosing it would place
    // it (replacing `replace_target` when a candidate replaces a part).
    void hover(const database::Database& db, const session::SessionState& state, std::optional<size_t> entry,
               std::optional<size_t> replace_target);
    // The session changed: the preview goes, the design is drawn again. The hovered entry is
    // kept, so the same hover does not rebuild a preview until the mouse moves to another.
    void session_changed() { preview_.reset(), dirty_ = true; }
    // The hovered entry is forgotten (a click on it): the next hover builds a fresh preview.
    void forget_hover() { preview_entry_.reset(); }
    void mark_dirty() { dirty_ = true; }

    // Before the frame is recorded: the picture, if anything changed.
    void prepare(const session::SessionState& state, bool outlines);
    // In the frame's pre-pass recording.
    void record(VkCommandBuffer commands);
    // After the frame: a picture not drawn (minimised) is made again for the next frame drawn.
    void after_frame();

private:
    ShadedPanel panel_;
    std::optional<std::vector<render::ShadedPicture>> pictures_;
    bool dirty_ = true;
    bool orbiting_ = false;
    glm::vec2 orbit_{0.0f}, pan_{0.0f};
    float zoom_ = 1.0f;
    std::optional<assembly::Design> preview_;
    std::optional<size_t> preview_entry_;
    size_t preview_first_new_ = 0;  // the preview's parts from here on are the hovered entry
};

}  // namespace s2d::studio
