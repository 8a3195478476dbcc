#pragma once
// The studio's windows, laid out each frame with Dear ImGui: the toolbar (classes, part
// labels, undo and redo, the retrieval settings, files), the canvas, the design, the gallery,
// the design's parts (remove, replace), the status line and the help; before the first class
// group is usable, the waiting screen with the build's progress. Widgets only queue what they
// ask for (DeferredActions) and record where they lay (WidgetMap).
#include <optional>
#include <string>

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

#include "engine/database/growing_database.h"
#include "engine/session/session.h"
#include "ui/studio/canvas_layer.h"
#include "ui/studio/design_view.h"
#include "ui/studio/gallery_view.h"
#include "ui/studio/image_pipeline.h"
#include "ui/studio/stroke_input.h"
#include "ui/studio/widgets.h"

namespace s2d::studio {

// What the panels ask the studio to do.
class StudioActions {
public:
    virtual void pick_class(database::ObjectClass c) = 0;
    virtual void apply(const nlohmann::json& step) = 0;
    virtual void undo() = 0;
    virtual void redo() = 0;
    virtual void choose_entry(size_t i) = 0;  // the gallery's entry i: a candidate or a suggestion
    virtual void save_session() = 0;
    virtual void export_design() = 0;
    virtual void open_saved_session() = 0;
    virtual void restore_recovered() = 0;
    virtual void hover_entry(std::optional<size_t> i) = 0;  // the gallery entry under the mouse, if any

protected:
    ~StudioActions() = default;
};

// The studio's own switches, which are not session steps.
struct UiState {
    bool eraser = false;
    bool outlines = false;  // the design, the thumbnails and exports drawn with outlines
    bool help = false;
    std::optional<size_t> replace_target;      // the design part a candidate click replaces
    std::optional<glm::vec2> pending_lambdas;  // slider values until the slider is let go
};

// What the panels show this frame besides the session.
struct PanelFrame {
    database::BuildStatus building;  // a copy: the source gives its status by value
    bool retrieving = false;
    bool drawing = false;  // a stroke under way (no hover preview then, nor during an orbit)
    std::string status;    // the last message, or empty
    std::string busy;      // the background job running, or empty
    double frame_ms = 0.0, retrieval_ms = 0.0, assembly_ms = 0.0;
    std::optional<size_t> recovered_steps;  // an earlier run's unsaved session is offered
};

class Panels {
public:
    Panels(ImagePipeline& images, CanvasLayer& canvas, DesignView& design, GalleryView& gallery, UiState& ui,
           WidgetMap& widgets, DeferredActions& later, StudioActions& actions);

    void build(const session::Session& session, const PanelFrame& frame);
    void build_waiting_screen(const database::BuildStatus& building, database::ObjectClass wanted);
    // Where the canvas lay in the last frame, for the pointer events.
    const CanvasArea& canvas_area() const { return canvas_area_; }

private:
    void toolbar(const session::Session& session, const PanelFrame& frame);
    void canvas_window(float top, float side);
    void design_window(const session::SessionState& state, float top, float side);
    void gallery_window(const session::Session& session, const PanelFrame& frame, float top, float side);
    void parts_window(const session::SessionState& state, float top, float side);
    void status_line(const session::Session& session, const PanelFrame& frame);
    void help_window();
    void record(const std::string& widget);
    // Whether the session's index has words for c's class group.
    static bool covers(const session::Session& session, database::ObjectClass c);

    ImagePipeline& images_;
    CanvasLayer& canvas_;
    DesignView& design_;
    GalleryView& gallery_;
    UiState& ui_;
    WidgetMap& widgets_;
    DeferredActions& later_;
    StudioActions& actions_;
    CanvasArea canvas_area_;
};

}  // namespace s2d::studio
