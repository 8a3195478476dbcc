#include "ui/studio/studio.h"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <optional>
#include <thread>

#define GLFW_INCLUDE_VULKAN
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <imgui.h>
#include <nlohmann/json.hpp>

#include "engine/gpu/check.h"
#include "engine/gpu/device_memory.h"
#include "engine/io/atomic_file.h"
#include "engine/render/shaded_gpu.h"
#include "engine/session/canvas_hits.h"
#include "ui/studio/canvas_layer.h"
#include "ui/studio/design_view.h"
#include "ui/studio/frame_stats.h"
#include "ui/studio/gallery_view.h"
#include "ui/studio/image_pipeline.h"
#include "ui/studio/imgui_layer.h"
#include "ui/studio/input_player.h"
#include "ui/studio/panels.h"
#include "ui/studio/shortcuts.h"
#include "ui/studio/stroke_input.h"
#include "ui/studio/studio_session.h"
#include "ui/studio/vulkan_window.h"

namespace s2d::studio {
namespace {

using nlohmann::json;
using Clock = std::chrono::steady_clock;

// The studio: the window's device objects, the views and the frame loop. What the user sees
// is laid out by Panels and drawn by the views; the session and its database live in
// StudioSession; scripted input comes through InputPlayer.
class Studio final : public StudioActions {
public:
    Studio(const StudioOptions& o, GLFWwindow* window, gpu::Context& context)
        : o_(o), window_(window), context_(context), vk_(context, window), shaded_(context, VK_SAMPLE_COUNT_4_BIT) {
        if (!o.input.empty())
            player_.emplace(read_input_script(o.input), o.input, o.out_dir, pointer_);  // before anything on the device
        textures_ = std::make_unique<TextureSet>(context, 4);
        canvas_ = std::make_unique<CanvasLayer>(*textures_);
        design_ = std::make_unique<DesignView>(*textures_, shaded_);
        gallery_ = std::make_unique<GalleryView>(*textures_, shaded_);
        imgui_ = std::make_unique<ImGuiLayer>(context, window, vk_);
        images_ = std::make_unique<ImagePipeline>(context, *textures_, vk_.render_pass());
        panels_ = std::make_unique<Panels>(*images_, *canvas_, *design_, *gallery_, ui_, widgets_, deferred_, *this);
        install_callbacks();
        host_ = std::make_unique<StudioSession>(o, [this] { state_changed(); });
        host_->start();
    }

    // Nothing in flight while the members go; after a device failure waiting can only fail too.
    ~Studio() {
        if (!device_lost_) vk_.wait_idle();
    }

    int run() {
        try {
            while (!glfwWindowShouldClose(window_) && !quit_) {
                // The waiting screen changes a few times a second: leave the cores to the build.
                if (host_->open())
                    glfwPollEvents();
                else
                    glfwWaitEventsTimeout(0.1);
                frame();
                if (o_.bench_frames > 0 && stats_.frames() >= o_.bench_frames) break;
            }
        } catch (const gpu::VulkanError& e) {
            return device_failed(e);
        }
        host_->finish();  // nothing asked is lost
        vk_.wait_idle();
        write_frame_stats();
        const bool open = host_->open();
        std::printf(
            "studio: %d frames, median %.1f ms, %d swapchain rebuilds; session at step %zu of %zu (autosave %s)\n",
            stats_.frames(), stats_.median_ms(), vk_.swapchain_rebuilds(), open ? host_->session().cursor() : 0,
            open ? host_->session().steps().size() : 0, host_->autosave_path().string().c_str());
        return player_ && !player_->error().empty() ? 1 : 0;
    }

    // The device or the window's swapchain failed for good (lost, out of memory, a rebuild that
    // kept failing): nothing more can be drawn, so the session is saved where the user will look
    // for it and the studio ends with the reason. The session itself needs no device.
    int device_failed(const gpu::VulkanError& e) {
        std::fprintf(stderr, "s2d studio: the Vulkan device failed, the studio cannot go on: %s\n", e.what());
        if (host_->open()) {
            try {
                host_->session().save(host_->autosave_path());
                // Not "--session PATH": the next start moves an unsaved autosave aside (recovery.h)
                // before it opens anything, and offers it with its restore button.
                std::fprintf(
                    stderr,
                    "s2d studio: the session (%zu steps) is saved in %s; the next studio started on %s offers it "
                    "(restore button)\n",
                    host_->session().steps().size(), host_->autosave_path().string().c_str(),
                    o_.out_dir.string().c_str());
            } catch (const std::exception& save_error) {
                std::fprintf(stderr, "s2d studio: and the session could not be saved: %s\n", save_error.what());
            }
        }
        device_lost_ = true;
        return 4;
    }

    // ---- what the panels ask for -----------------------------------------------------------
    void pick_class(database::ObjectClass c) override { host_->pick_class(c); }
    void apply(const json& step) override { host_->apply(step); }
    void undo() override { host_->undo(); }
    void redo() override { host_->redo(); }
    // A candidate takes the picked part's place (and the pick is used up); a suggestion is added
    // and leaves the pick for the candidates to come.
    void choose_entry(size_t i) override {
        const bool candidates = !host_->session().state().candidates.empty();
        host_->choose_entry(i, candidates ? std::exchange(ui_.replace_target, std::nullopt) : std::nullopt);
    }
    void save_session() override { host_->save(); }
    void export_design() override { host_->export_design(ui_.outlines); }
    void open_saved_session() override { host_->open_saved(); }
    void restore_recovered() override { host_->restore_recovered(); }
    void hover_entry(std::optional<size_t> i) override {
        design_->hover(host_->db(), host_->session().state(), i, ui_.replace_target);
    }

private:
    void install_callbacks() {
        glfwSetWindowUserPointer(window_, this);
        glfwSetKeyCallback(window_, [](GLFWwindow* w, int key, int sc, int action, int mods) {
            ImGui_ImplGlfw_KeyCallback(w, key, sc, action, mods);
            if (action == GLFW_PRESS && !ImGui::GetIO().WantTextInput)
                static_cast<Studio*>(glfwGetWindowUserPointer(w))->key(key, mods);
        });
        // Every cursor position and button change as it comes, for the canvas (stroke_input.h);
        // Dear ImGui still gets the buttons (its backend here reads the cursor once a frame).
        glfwSetCursorPosCallback(window_, [](GLFWwindow* w, double x, double y) {
            static_cast<Studio*>(glfwGetWindowUserPointer(w))
                ->pointer_.push({PointerEvent::Kind::Move, {float(x), float(y)}});
        });
        glfwSetMouseButtonCallback(window_, [](GLFWwindow* w, int button, int action, int mods) {
            ImGui_ImplGlfw_MouseButtonCallback(w, button, action, mods);
            if (button != GLFW_MOUSE_BUTTON_LEFT) return;
            double x = 0, y = 0;
            glfwGetCursorPos(w, &x, &y);
            static_cast<Studio*>(glfwGetWindowUserPointer(w))
                ->pointer_.push({action == GLFW_PRESS ? PointerEvent::Kind::Press : PointerEvent::Kind::Release,
                                 {float(x), float(y)}});
        });
    }

    // After every change of the session's state: what shows it is drawn again.
    void state_changed() {
        const session::SessionState& s = host_->session().state();
        if (ui_.replace_target &&
            (*ui_.replace_target >= s.design.parts.size() || s.design.parts[*ui_.replace_target].mirror_of >= 0))
            ui_.replace_target.reset();
        canvas_dirty_ = true;
        design_->session_changed();
        gallery_->mark_dirty();
        // A scripted run says where the session is after each change, as it happens (the kill
        // trials read it to know what the autosave must hold).
        const session::Session& session = host_->session();
        if (player_ && (logged_steps_ != session.steps().size() || logged_cursor_ != session.cursor())) {
            logged_steps_ = session.steps().size(), logged_cursor_ = session.cursor();
            std::printf("studio: session at step %zu of %zu\n", logged_cursor_, logged_steps_);
            std::fflush(stdout);
        }
    }

    // The pointer events since the last frame, in order, on the canvas laid out last frame.
    void handle_pointer_events() {
        std::vector<PointerEvent> events = pointer_.take();
        if (!host_->open()) return;
        for (StrokeAction& a : stroke_input_.feed(events, panels_->canvas_area(), ui_.eraser)) {
            switch (a.kind) {
                case StrokeAction::Kind::Segment: canvas_->ink_segment(a.a, a.b); break;  // drawn as it comes
                case StrokeAction::Kind::Finished: finish_stroke(std::move(a.points)); break;
                case StrokeAction::Kind::Erase:
                    if (std::optional<size_t> i = session::nearest_stroke(host_->session().state().sketch, a.a, 12.0f))
                        host_->apply({{"op", "erase_stroke"}, {"index", *i}});
                    break;
            }
        }
    }

    void finish_stroke(std::vector<glm::vec2> stroke) {
        if (stroke.size() < 2) return;
        // The label the user is drawing: the one picked, else a guess from where the stroke lies.
        const session::SessionState& s = host_->session().state();
        if (s.label.empty()) host_->apply({{"op", "label"}, {"label", session::guess_label(host_->db(), s, stroke)}});
        json points = json::array();
        for (glm::vec2 p : stroke) points.push_back({p.x, p.y});
        host_->apply({{"op", "stroke"}, {"points", points}});
        stats_.stroke_ended();
        canvas_dirty_ = false;  // the stroke is already on the canvas; nothing to redraw
    }

    void key(int glfw_key, int mods) {
        const std::optional<Shortcut> s = shortcut_for(glfw_key, mods);
        if (!s) return;
        if (!host_->open()) {  // the waiting screen: only quitting
            if (s->command == Command::Quit) quit_ = true;
            return;
        }
        switch (s->command) {
            case Command::Undo: undo(); break;
            case Command::Redo: redo(); break;
            case Command::SaveSession: save_session(); break;
            case Command::OpenSession: open_saved_session(); break;
            case Command::Export: export_design(); break;
            case Command::ToggleEraser: ui_.eraser = !ui_.eraser; break;
            case Command::ClearSketch: apply({{"op", "clear_sketch"}}); break;
            case Command::ToggleHelp: ui_.help = !ui_.help; break;
            case Command::Quit: quit_ = true; break;
            case Command::ChooseEntry: choose_entry(s->entry); break;
        }
    }

    // ---- the frame ---------------------------------------------------------------------------
    void frame() {
        const auto t0 = Clock::now();
        handle_pointer_events();
        if (host_->poll(stroke_input_.drawing())) gallery_->mark_dirty();
        imgui_->new_frame();
        if (player_) player_->play(scripted_view());
        ImGui::NewFrame();
        if (host_->open())
            panels_->build(host_->session(), panel_frame());
        else
            panels_->build_waiting_screen(host_->source().status(), host_->wanted_class());
        ImGui::Render();
        DeferredActions actions = std::move(deferred_);
        deferred_.clear();
        for (auto& a : actions) a();
        if (host_->open()) {
            const session::SessionState& s = host_->session().state();
            if (canvas_dirty_) canvas_->redraw(host_->db(), s), canvas_dirty_ = false;
            design_->prepare(s, ui_.outlines);
            // From the end of a stroke to its candidates on screen (this frame shows them).
            if (gallery_->prepare(host_->db(), s, ui_.outlines) && !s.candidates.empty()) stats_.candidates_shown();
        }
        const std::filesystem::path shot = std::exchange(pending_screenshot_, {});
        const bool drawn = vk_.draw(
            [&](VkCommandBuffer cmd) {
                canvas_->texture().record_upload(cmd);
                design_->record(cmd);
                gallery_->record(cmd);
            },
            [&](VkCommandBuffer cmd) {
                images_->begin_frame(cmd);
                imgui_->record(cmd);
            },
            shot);
        if (!drawn && !shot.empty()) pending_screenshot_ = shot;  // minimised: take it when there is a frame again
        design_->after_frame();
        gallery_->after_frame();
        if (!drawn) glfwWaitEventsTimeout(0.05);
        // --slow-frames: a frame at least this long, as on a loaded machine.
        if (o_.slow_frame_ms > 0) std::this_thread::sleep_until(t0 + std::chrono::milliseconds(o_.slow_frame_ms));
        stats_.frame_done(t0, gpu::live_device_allocations());
    }

    PanelFrame panel_frame() {
        PanelFrame f;
        f.building = host_->source().status();
        f.retrieving = host_->retrieving();
        f.drawing = stroke_input_.drawing();
        f.status = host_->status();
        f.busy = host_->busy();
        f.frame_ms = stats_.recent_median_ms();
        f.retrieval_ms = host_->retrieval_ms();
        f.assembly_ms = host_->assembly_ms();
        if (host_->recovered()) f.recovered_steps = host_->recovered()->steps;
        return f;
    }

    ScriptedStudio scripted_view() {
        ScriptedStudio v{widgets_};
        v.canvas_origin = panels_->canvas_area().origin;
        v.session_open = host_->open();
        v.gallery_ready = [this] {
            return !host_->retrieving() && !host_->session().state().candidates.empty() && !gallery_->dirty();
        };
        v.press_key = [this](const std::string& name) {
            const NamedKey k = key_named(name);
            key(k.key, k.mods);
        };
        v.screenshot = [this](const std::filesystem::path& p) { pending_screenshot_ = p; };
        v.quit = [this] { quit_ = true; };
        v.window = window_;
        return v;
    }

    void write_frame_stats() {
        if (o_.frame_stats.empty() || !host_->open()) return;
        const session::Session& session = host_->session();
        const json state = {{"strokes", session.state().sketch.strokes.size()},
                            {"design_parts", session.state().design.parts.size()},
                            {"width", vk_.extent().width},
                            {"height", vk_.extent().height},
                            {"device", context_.device_info().name},
                            {"swapchain_rebuilds", vk_.swapchain_rebuilds()}};
        const json memory = {{"session_history_mb", double(session.history_bytes()) / 1048576.0},
                             {"meshes_on_device_mb", double(shaded_.meshes().resident_bytes()) / 1048576.0},
                             {"meshes_on_device", shaded_.meshes().resident_meshes()},
                             {"device_blocks_at_end", gpu::live_device_allocations()},
                             {"steps", session.steps().size()}};
        const json summary = stats_.summary(state, memory);
        if (!summary.is_null()) io::write_file_atomically(o_.frame_stats, summary.dump(1) + "\n");
    }

    const StudioOptions& o_;
    GLFWwindow* window_;
    gpu::Context& context_;
    VulkanWindow vk_;
    render::ShadedRendererGpu shaded_;  // the design panel and the thumbnails
    std::unique_ptr<TextureSet> textures_;
    std::unique_ptr<CanvasLayer> canvas_;
    std::unique_ptr<DesignView> design_;
    std::unique_ptr<GalleryView> gallery_;
    std::unique_ptr<ImGuiLayer> imgui_;  // after the window's render pass
    std::unique_ptr<ImagePipeline> images_;
    UiState ui_;
    WidgetMap widgets_;
    DeferredActions deferred_;
    std::unique_ptr<Panels> panels_;
    PointerQueue pointer_;
    StrokeInput stroke_input_;
    std::optional<InputPlayer> player_;  // after the pointer queue its thread writes to
    FrameStats stats_;
    std::unique_ptr<StudioSession> host_;
    bool canvas_dirty_ = true, quit_ = false, device_lost_ = false;
    std::filesystem::path pending_screenshot_;
    size_t logged_steps_ = SIZE_MAX, logged_cursor_ = SIZE_MAX;
};

}  // namespace

int run_studio(const StudioOptions& o) {
    const char* display = std::getenv("DISPLAY");
    const char* wayland = std::getenv("WAYLAND_DISPLAY");
    if ((!display || !*display) && (!wayland || !*wayland))
        throw std::runtime_error(
            "no display (neither DISPLAY nor WAYLAND_DISPLAY is set): the studio needs a window. Without one, "
            "design headlessly: s2d design default --script ui/demos/demo-chair.json --out DIR");
    if (!glfwInit())
        throw std::runtime_error("cannot open the display " + std::string(display ? display : wayland) +
                                 " (glfwInit failed)");
    struct Terminate {
        ~Terminate() { glfwTerminate(); }
    } terminate;
    if (!glfwVulkanSupported()) throw std::runtime_error("GLFW finds no Vulkan loader for windows");
    uint32_t n = 0;
    const char** required = glfwGetRequiredInstanceExtensions(&n);
    gpu::ContextOptions co = o.context;
    co.surface_support = true;
    for (uint32_t i = 0; i < n; ++i) co.surface_extensions.push_back(required[i]);
    gpu::Context context(co);
    glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);
    GLFWwindow* window = glfwCreateWindow(o.width, o.height, "s2d studio", nullptr, nullptr);
    if (!window) throw std::runtime_error("cannot create a window on the display");
    int code = 0;
    const long blocks_before = gpu::live_device_allocations();
    {
        Studio studio(o, window, context);
        code = studio.run();
    }
    // Everything the studio allocated on the device is freed with it.
    const long left = gpu::live_device_allocations() - blocks_before;
    if (left == 0)
        std::printf("studio: device memory back to its %ld blocks at exit\n", blocks_before);
    else
        std::fprintf(stderr, "s2d studio: %ld device memory blocks still allocated at exit (a leak)\n", left),
            code = code ? code : 1;
    glfwDestroyWindow(window);
    return code;
}

}  // namespace s2d::studio
