#include "ui/studio/panels.h"

#include <algorithm>

#include <imgui.h>

#include "engine/session/gallery.h"
#include "ui/studio/shortcuts.h"

namespace s2d::studio {
namespace {

constexpr ImGuiWindowFlags kFixed = ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
                                    ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoBringToFrontOnFocus;
const ImVec4 kCurrentClass(0.2f, 0.5f, 0.9f, 1.0f), kCurrentLabel(0.2f, 0.6f, 0.3f, 1.0f),
    kPickedPart(0.95f, 0.75f, 0.25f, 1.0f);

// A button drawn in `colour` when `current`.
bool highlighted_button(const char* text, bool current, const ImVec4& colour, bool small = false) {
    if (current) ImGui::PushStyleColor(ImGuiCol_Button, colour);
    const bool pressed = small ? ImGui::SmallButton(text) : ImGui::Button(text);
    if (current) ImGui::PopStyleColor();
    return pressed;
}

void append_note(std::string& note, const std::string& more) { note += (note.empty() ? "" : " | ") + more; }

}  // namespace

Panels::Panels(ImagePipeline& images, CanvasLayer& canvas, DesignView& design, GalleryView& gallery, UiState& ui,
               WidgetMap& widgets, DeferredActions& later, StudioActions& actions)
    : images_(images),
      canvas_(canvas),
      design_(design),
      gallery_(gallery),
      ui_(ui),
      widgets_(widgets),
      later_(later),
      actions_(actions) {}

void Panels::record(const std::string& widget) {
    const ImVec2 lo = ImGui::GetItemRectMin(), hi = ImGui::GetItemRectMax();
    widgets_[widget] = {{lo.x, lo.y}, {hi.x, hi.y}};
}

bool Panels::covers(const session::Session& session, database::ObjectClass c) {
    const retrieval::RetrievalIndex& index = session.index();
    for (uint32_t id = 0; id < index.part_count(); ++id)
        if (database::class_group(session.db().models[index.part(id).model].object_class) == database::class_group(c))
            return index.described(id);
    return false;
}

void Panels::build_waiting_screen(const database::BuildStatus& st, database::ObjectClass wanted) {
    const ImGuiIO& io = ImGui::GetIO();
    ImGui::SetNextWindowPos({io.DisplaySize.x * 0.5f - 260, io.DisplaySize.y * 0.5f - 150});
    ImGui::SetNextWindowSize({520, 300});
    ImGui::Begin("preparing the default database", nullptr,
                 ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoSavedSettings);
    ImGui::TextWrapped(
        "First run: s2d draws every part of its 300 models from 169 views. Sketching opens as soon as the class "
        "you start with is drawn (its group: chairs and tables, airplanes and birds, vases, lamps); the rest "
        "goes on while you work, and a later run opens at once.");
    ImGui::Separator();
    ImGui::Text("now: %s", st.stage.c_str());
    if (st.total > 0)
        ImGui::ProgressBar(float(st.done) / float(st.total), {-1, 0},
                           (std::to_string(st.done) + " / " + std::to_string(st.total)).c_str());
    if (!st.error.empty()) ImGui::TextColored({0.8f, 0.1f, 0.1f, 1.0f}, "the build failed: %s", st.error.c_str());
    ImGui::TextUnformatted("start with:");
    for (database::ObjectClass c : database::kAllClasses) {
        const std::string name = database::class_name(c);
        ImGui::SameLine();
        if (highlighted_button((name + "##start").c_str(), c == wanted, kCurrentClass))
            later_.push_back([this, c] { actions_.pick_class(c); });
        record("class:" + name);
    }
    for (database::ObjectClass c : database::kAllClasses) {
        const auto it = st.classes.find(c);
        const float f = it == st.classes.end() || it->second.parts == 0
                            ? 0.0f
                            : float(it->second.described) / float(it->second.parts);
        ImGui::ProgressBar(f, {-1, 0}, database::class_progress_text(st, c, false).c_str());
    }
    ImGui::End();
}

void Panels::build(const session::Session& session, const PanelFrame& frame) {
    const float top = 68, side = float(session::kCanvasSize);
    toolbar(session, frame);
    canvas_window(top, side);
    design_window(session.state(), top, side);
    gallery_window(session, frame, top, side);
    parts_window(session.state(), top, side);
    status_line(session, frame);
    if (ui_.help) help_window();
}

void Panels::toolbar(const session::Session& session, const PanelFrame& frame) {
    const session::SessionState& s = session.state();
    const ImGuiIO& io = ImGui::GetIO();
    ImGui::SetNextWindowPos({0, 0});
    ImGui::SetNextWindowSize({io.DisplaySize.x, 64});
    ImGui::Begin("toolbar", nullptr, kFixed | ImGuiWindowFlags_NoTitleBar);
    for (database::ObjectClass c : database::kAllClasses) {
        const std::string name = database::class_name(c);
        // A class still building shows how far it is ("airplane 40%"); its id stays its name.
        const std::string text = database::class_progress_text(frame.building, c, covers(session, c)) + "##" + name;
        if (highlighted_button(text.c_str(), s.has_class && s.object_class == c, kCurrentClass))
            later_.push_back([this, c] { actions_.pick_class(c); });
        record("class:" + name);
        ImGui::SameLine();
    }
    ImGui::TextUnformatted("  drawing:");
    for (const std::string& label : database::class_labels(s.object_class)) {
        ImGui::SameLine();
        if (highlighted_button(label.c_str(), s.label == label, kCurrentLabel, true))
            later_.push_back([this, label] { actions_.apply({{"op", "label"}, {"label", label}}); });
        record("label:" + label);
    }
    auto button = [&](const char* text, const char* widget, std::function<void()> action) {
        if (ImGui::Button(text)) later_.push_back(std::move(action));
        record(widget);
        ImGui::SameLine();
    };
    button("undo", "undo", [this] { actions_.undo(); });
    button("redo", "redo", [this] { actions_.redo(); });
    button("clear", "clear", [this] { actions_.apply({{"op", "clear_sketch"}}); });
    ImGui::Checkbox("eraser", &ui_.eraser);
    record("eraser");
    ImGui::SameLine();
    if (ImGui::Checkbox("outlines", &ui_.outlines)) design_.mark_dirty(), gallery_.mark_dirty();
    record("outlines");
    ImGui::SameLine();
    // The weights are one step when the slider is let go, not one per frame of dragging.
    ImGui::SetNextItemWidth(110);
    float l1 = float(s.lambda1), l2 = float(s.lambda2);
    bool changed = ImGui::SliderFloat("lambda1", &l1, 0.0f, 1.0f, "%.2f");
    const bool released1 = ImGui::IsItemDeactivatedAfterEdit();
    ImGui::SameLine();
    ImGui::SetNextItemWidth(110);
    changed |= ImGui::SliderFloat("lambda2", &l2, 0.0f, 1.0f, "%.2f");
    const bool released2 = ImGui::IsItemDeactivatedAfterEdit();
    if (changed) ui_.pending_lambdas = glm::vec2(l1, l2);
    if ((released1 || released2) && ui_.pending_lambdas) {
        later_.push_back([this, l = *ui_.pending_lambdas] {
            actions_.apply({{"op", "lambda"}, {"lambda1", l.x}, {"lambda2", l.y}});
        });
        ui_.pending_lambdas.reset();
    }
    ImGui::SameLine();
    ImGui::SetNextItemWidth(90);
    int top = int(s.top);
    ImGui::SliderInt("top", &top, 4, 12);
    if (ImGui::IsItemDeactivatedAfterEdit() && size_t(top) != s.top)
        later_.push_back([this, top] { actions_.apply({{"op", "top"}, {"top", top}}); });
    ImGui::SameLine();
    button("save session", "save", [this] { actions_.save_session(); });
    button("export", "export", [this] { actions_.export_design(); });
    button("open session", "open", [this] { actions_.open_saved_session(); });
    if (ImGui::Button("help (F1)")) ui_.help = !ui_.help;
    record("help");
    if (frame.recovered_steps) {
        ImGui::SameLine();
        const std::string text = "restore unsaved session (" + std::to_string(*frame.recovered_steps) + " steps)";
        if (ImGui::Button(text.c_str())) later_.push_back([this] { actions_.restore_recovered(); });
        record("restore");
    }
    ImGui::End();
}

void Panels::canvas_window(float top, float side) {
    ImGui::SetNextWindowPos({4, top});
    ImGui::SetNextWindowSize({side + 16, side + 40});
    ImGui::Begin("canvas (sketch here)", nullptr, kFixed);
    const ImVec2 origin = ImGui::GetCursorScreenPos();
    images_.image(canvas_.texture().shown(), {side, side});
    record("canvas");
    // Strokes come from the pointer events, on the canvas as laid out here; not while the
    // help lies over it.
    canvas_area_ = {{origin.x, origin.y}, side, !ui_.help};
    ImGui::End();
}

void Panels::design_window(const session::SessionState& state, float top, float side) {
    ImGui::SetNextWindowPos({side + 24, top});
    ImGui::SetNextWindowSize({side + 16, side + 40});
    ImGui::Begin("design (drag to orbit, wheel to zoom)", nullptr, kFixed);
    images_.image(design_.image(), {side, side});
    record("design");
    if (std::optional<glm::vec2> view = design_.handle_mouse(ImGui::GetIO(), ImGui::IsItemHovered(), side, state))
        later_.push_back([this, v = *view] { actions_.apply({{"op", "view"}, {"azimuth", v.x}, {"elevation", v.y}}); });
    ImGui::End();
}

void Panels::gallery_window(const session::Session& session, const PanelFrame& frame, float top, float side) {
    const session::Gallery gallery = session::gallery_of(session.db(), session.state(), GalleryView::kEntries);
    const float thumb = float(GalleryView::kThumb);
    ImGui::SetNextWindowPos({2 * side + 44, top});
    ImGui::SetNextWindowSize({std::max(ImGui::GetIO().DisplaySize.x - 2 * side - 48, 2.0f * thumb + 40), side + 40});
    ImGui::Begin(gallery.candidates ? "candidates (click to place)" : "suggestions (click to add)", nullptr, kFixed);
    if (frame.retrieving) ImGui::TextUnformatted("retrieving...");
    std::optional<size_t> hover;
    for (size_t i = 0; i < gallery.entries.size(); ++i) {
        ImGui::PushID(int(i));
        ImGui::BeginGroup();
        const bool clicked = images_.image_button("thumb", gallery_.tile(i), {thumb, thumb});
        record((gallery.candidates ? "candidate:" : "suggestion:") + std::to_string(i));
        if (ImGui::IsItemHovered()) hover = i;
        ImGui::TextUnformatted(session::gallery_caption(gallery, i).c_str());
        ImGui::EndGroup();
        ImGui::PopID();
        if (i % 2 == 0) ImGui::SameLine();
        if (clicked)
            later_.push_back([this, i] {
                design_.forget_hover();
                actions_.choose_entry(i);
            });
    }
    ImGui::End();
    if (!frame.drawing && !design_.orbiting()) later_.push_back([this, hover] { actions_.hover_entry(hover); });
}

void Panels::parts_window(const session::SessionState& state, float top, float side) {
    ImGui::SetNextWindowPos({4, top + side + 44});
    ImGui::SetNextWindowSize({2 * side + 36, std::max(ImGui::GetIO().DisplaySize.y - top - side - 70, 40.0f)});
    ImGui::Begin("parts", nullptr, kFixed | ImGuiWindowFlags_NoTitleBar);
    ImGui::Text("design: %zu parts", state.design.parts.size());
    for (size_t i = 0; i < state.design.parts.size(); ++i) {
        const assembly::PlacedPart& p = state.design.parts[i];
        if (p.mirror_of >= 0) continue;  // a mirrored copy goes and comes with its part
        ImGui::SameLine();
        if (ImGui::SmallButton(("x " + p.label + "##" + std::to_string(i)).c_str()))
            later_.push_back([this, i] { actions_.apply({{"op", "remove"}, {"index", i}}); });
        record("remove:" + std::to_string(i));
        // Replace: pick the part, sketch its new shape (or not), click a candidate.
        ImGui::SameLine();
        const bool picked = ui_.replace_target == i;
        if (highlighted_button(("replace " + p.label + "##r" + std::to_string(i)).c_str(), picked, kPickedPart, true))
            later_.push_back([this, i, picked, label = p.label] {
                if (picked) return ui_.replace_target.reset();
                ui_.replace_target = i;
                actions_.apply({{"op", "label"}, {"label", label}});
            });
        record("replace:" + std::to_string(i));
    }
    ImGui::End();
}

void Panels::status_line(const session::Session& session, const PanelFrame& frame) {
    const session::SessionState& s = session.state();
    const ImGuiIO& io = ImGui::GetIO();
    ImGui::SetNextWindowPos({0, io.DisplaySize.y - 24});
    ImGui::SetNextWindowSize({io.DisplaySize.x, 24});
    ImGui::Begin("status", nullptr, kFixed | ImGuiWindowFlags_NoTitleBar);
    std::string note = frame.status.empty() ? (ui_.eraser ? "eraser on" : "") : frame.status;
    if (!frame.busy.empty()) append_note(note, frame.busy + "...");
    if (ui_.replace_target && *ui_.replace_target < s.design.parts.size())
        append_note(note, "replacing the " + s.design.parts[*ui_.replace_target].label +
                              ": sketch it anew (or not) and click a candidate");
    if (!frame.building.complete) {
        std::string building = "building: " + frame.building.stage;
        if (frame.building.total)
            building += " " + std::to_string(frame.building.done) + "/" + std::to_string(frame.building.total);
        append_note(note, building);
        if (s.has_class && !covers(session, s.object_class))
            append_note(note, std::string(database::class_group_name(database::class_group(s.object_class))) +
                                  ": candidates once drawn");
    }
    ImGui::Text("frame %.1f ms | retrieval %.1f ms | assembly %.1f ms | %zu strokes | step %zu of %zu | %s",
                frame.frame_ms, frame.retrieval_ms, frame.assembly_ms, s.sketch.strokes.size(), session.cursor(),
                session.steps().size(), note.c_str());
    ImGui::End();
}

void Panels::help_window() {
    const ImGuiIO& io = ImGui::GetIO();
    ImGui::SetNextWindowPos({io.DisplaySize.x * 0.5f - 200, io.DisplaySize.y * 0.5f - 130}, ImGuiCond_Appearing);
    ImGui::Begin("help", &ui_.help, ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoSavedSettings);
    ImGui::TextUnformatted(help_text());
    ImGui::End();
}

}  // namespace s2d::studio
