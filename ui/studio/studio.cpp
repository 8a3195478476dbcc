#include "ui/studio/studio.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <atomic>
#include <deque>
#include <thread>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <random>
#include <tuple>

#include <unistd.h>

#define GLFW_INCLUDE_VULKAN
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_vulkan.h>
#include <nlohmann/json.hpp>

#include "engine/gpu/check.h"
#include "engine/gpu/device_memory.h"
#include "engine/io/atomic_file.h"
#include "engine/render/shaded_cpu.h"
#include "engine/render/shaded_gpu.h"
#include "engine/session/recovery.h"
#include "engine/session/export.h"
#include "engine/session/line_drawing.h"
#include "engine/session/script.h"
#include "ui/studio/background_task.h"
#include "ui/studio/database_updates.h"
#include "ui/studio/image_pipeline.h"
#include "ui/studio/input_script.h"
#include "ui/studio/retrieval_worker.h"
#include "ui/studio/stroke_input.h"
#include "ui/studio/shaded_panel.h"
#include "ui/studio/texture.h"
#include "ui/studio/vulkan_window.h"

namespace s2d::studio {
namespace {

using nlohmann::json;
using Clock = std::chrono::steady_clock;

constexpr int kCanvas = session::kCanvasSize;
constexpr int kThumb = 112;
constexpr int kThumbs = 12;
constexpr int kThumbColumns = 4;  // of the thumbnail atlas

void check_vk(VkResult r) {
    if (r != VK_SUCCESS) throw std::runtime_error(std::string("Dear ImGui's Vulkan backend: ") + gpu::result_name(r));
}

// A thick segment stamped into an RGBA picture (the strokes are drawn once, as they come).
void stamp_segment(uint8_t* rgba, int w, int h, glm::vec2 a, glm::vec2 b, float radius, const uint8_t color[3]) {
    glm::vec2 lo = glm::min(a, b) - radius - 1.0f, hi = glm::max(a, b) + radius + 1.0f;
    int x0 = std::max(0, int(lo.x)), y0 = std::max(0, int(lo.y)), x1 = std::min(w - 1, int(hi.x)), y1 = std::min(h - 1, int(hi.y));
    glm::vec2 ab = b - a;
    float len2 = std::max(glm::dot(ab, ab), 1e-6f);
    for (int y = y0; y <= y1; ++y)
        for (int x = x0; x <= x1; ++x) {
            glm::vec2 p(float(x) + 0.5f, float(y) + 0.5f);
            float t = std::clamp(glm::dot(p - a, ab) / len2, 0.0f, 1.0f);
            if (glm::distance(p, a + t * ab) > radius) continue;
            uint8_t* px = rgba + (size_t(y) * size_t(w) + size_t(x)) * 4;
            px[0] = color[0], px[1] = color[1], px[2] = color[2];
        }
}

const uint8_t kStrokeColor[3] = {20, 60, 200};

// This process's resident memory in MB (Linux: /proc/self/statm), 0 where unknown.
double resident_mb() {
    std::FILE* f = std::fopen("/proc/self/statm", "r");
    if (!f) return 0.0;
    long pages = 0, resident = 0;
    const int read = std::fscanf(f, "%ld %ld", &pages, &resident);
    std::fclose(f);
    return read == 2 ? double(resident) * double(sysconf(_SC_PAGESIZE)) / (1024.0 * 1024.0) : 0.0;
}

struct Rect {
    ImVec2 lo, hi;
    ImVec2 centre() const { return {(lo.x + hi.x) * 0.5f, (lo.y + hi.y) * 0.5f}; }
};

class Studio {
public:
    Studio(const StudioOptions& o, GLFWwindow* window, gpu::Context& context)
        : o_(o), window_(window), context_(context), vk_(context, window), shaded_(context, VK_SAMPLE_COUNT_4_BIT), updates_(*o.db) {
        if (!o.input.empty()) script_ = read_input_script(o.input);  // before anything on the device
        // A run killed or crashed before it saved left its work in the autosave, which this run
        // is about to overwrite: it is kept under a name of its own and offered (restore button).
        recovered_ = session::keep_unsaved_autosave(o_.out_dir / "studio-session.json.autosave", o_.out_dir / "studio-session.json");
        if (recovered_)
            std::printf("studio: the last session ended unsaved; its %zu steps are kept in %s (restore button)\n", recovered_->steps,
                        recovered_->path.string().c_str());
        textures_ = std::make_unique<TextureSet>(context, 4);
        canvas_tex_ = std::make_unique<Texture>(*textures_, kCanvas, kCanvas);
        design_panel_ = std::make_unique<ShadedPanel>(*textures_, shaded_, kCanvas, 1, 1);
        thumbs_ = std::make_unique<ShadedPanel>(*textures_, shaded_, kThumb, kThumbColumns, (kThumbs + kThumbColumns - 1) / kThumbColumns);
        init_imgui();
        images_ = std::make_unique<ImagePipeline>(context, *textures_, vk_.render_pass());
        glfwSetWindowUserPointer(window, this);
        glfwSetKeyCallback(window, [](GLFWwindow* w, int key, int sc, int action, int mods) {
            ImGui_ImplGlfw_KeyCallback(w, key, sc, action, mods);
            if (action == GLFW_PRESS && !ImGui::GetIO().WantTextInput) static_cast<Studio*>(glfwGetWindowUserPointer(w))->shortcut(key, mods);
        });
        // Every cursor position and button change as it comes, for the canvas (stroke_input.h);
        // Dear ImGui still gets the buttons (its backend here reads the cursor once a frame).
        glfwSetCursorPosCallback(window, [](GLFWwindow* w, double x, double y) {
            static_cast<Studio*>(glfwGetWindowUserPointer(w))->pointer_.push({PointerEvent::Kind::Move, {float(x), float(y)}});
        });
        glfwSetMouseButtonCallback(window, [](GLFWwindow* w, int button, int action, int mods) {
            ImGui_ImplGlfw_MouseButtonCallback(w, button, action, mods);
            if (button != GLFW_MOUSE_BUTTON_LEFT) return;
            double x = 0, y = 0;
            glfwGetCursorPos(w, &x, &y);
            static_cast<Studio*>(glfwGetWindowUserPointer(w))
                ->pointer_.push({action == GLFW_PRESS ? PointerEvent::Kind::Press : PointerEvent::Kind::Release, {float(x), float(y)}});
        });
        // A finished database opens at once; one still building opens when the chair's group
        // is drawn (or the class picked on the waiting screen), and the window shows progress.
        o.db->prefer(wanted_class_);
        if (std::shared_ptr<const database::Database> db = o.db->ready_for(wanted_class_)) {
            IndexedDatabase first;
            first.db = db;
            first.index = std::make_unique<retrieval::RetrievalIndex>(*db);
            adopt(std::move(first));
        }
    }


    // Nothing in flight while the members go; after a device failure waiting can only fail too.
    ~Studio() {
        if (!device_lost_) vk_.wait_idle();
    }

    int run() {
        try {
            while (!glfwWindowShouldClose(window_) && !quit_) {
                // The waiting screen changes a few times a second: leave the cores to the build.
                if (session_) glfwPollEvents();
                else glfwWaitEventsTimeout(0.1);
                frame();
                if (o_.bench_frames > 0 && frames_ >= o_.bench_frames) break;
            }
        } catch (const gpu::VulkanError& e) {
            return device_failed(e);
        }
        for (const std::string& error : background_.drain()) std::fprintf(stderr, "s2d studio: %s\n", error.c_str());  // nothing asked is lost
        vk_.wait_idle();
        write_frame_stats();
        std::vector<double> v = frame_ms_;
        std::sort(v.begin(), v.end());
        std::printf("studio: %d frames, median %.1f ms, %d swapchain rebuilds; session at step %zu of %zu (autosave %s)\n", frames_,
                    v.empty() ? 0.0 : v[v.size() / 2], vk_.swapchain_rebuilds(), session_ ? session_->cursor() : 0,
                    session_ ? session_->steps().size() : 0, (o_.out_dir / "studio-session.json.autosave").string().c_str());
        return script_error_.empty() ? 0 : 1;
    }

    const std::string& script_error() const { return script_error_; }

    // The device or the window's swapchain failed for good (lost, out of memory, a rebuild that
    // kept failing): nothing more can be drawn, so the session is saved where the user will look
    // for it and the studio ends with the reason. The session itself needs no device.
    int device_failed(const gpu::VulkanError& e) {
        std::fprintf(stderr, "s2d studio: the Vulkan device failed, the studio cannot go on: %s\n", e.what());
        if (session_) {
            const std::filesystem::path path = o_.out_dir / "studio-session.json.autosave";
            try {
                session_->save(path);
                // Not "--session PATH": the next start moves an unsaved autosave aside (recovery.h)
                // before it opens anything, and offers it with its restore button.
                std::fprintf(stderr, "s2d studio: the session (%zu steps) is saved in %s; the next studio started on %s offers it "
                             "(restore button)\n",
                             session_->steps().size(), path.string().c_str(), o_.out_dir.string().c_str());
            } catch (const std::exception& save_error) {
                std::fprintf(stderr, "s2d studio: and the session could not be saved: %s\n", save_error.what());
            }
        }
        device_lost_ = true;
        return 4;
    }

private:
    // ---- the database (it may still be building) --------------------------------------------
    session::SessionOptions session_options() const {
        session::SessionOptions so;
        so.defer_retrieval = true;
        so.autosave = o_.out_dir / "studio-session.json.autosave";
        return so;
    }

    // Takes a database and its index: the first one starts the session; a newer one (a class
    // group finished) replaces the index and the session replayed on it, unless the user has
    // moved on since the replay started (then it is made again).
    void adopt(IndexedDatabase next) {
        if (!session_) {
            db_ = std::move(next.db);
            index_ = std::move(next.index);
            session_ = std::make_unique<session::Session>(*index_, session_options());
            worker_ = std::make_unique<RetrievalWorker>(*session_);
            if (!o_.session.empty()) open_session(o_.session, true);
            if (o_.session.empty() || session_->steps().empty()) apply({{"op", "class"}, {"class", database::class_name(wanted_class_)}});
            if (o_.bench_strokes > 0) add_bench_content();
            return;
        }
        if (next.steps != session_->steps() || next.cursor != session_->cursor()) return;
        worker_.reset();  // joins: nothing may use the old session's encoder while it goes
        session_ = std::move(next.session);
        index_ = std::move(next.index);  // after the session that used it
        db_ = std::move(next.db);
        worker_ = std::make_unique<RetrievalWorker>(*session_);
        state_changed();
    }

    void update_database() {
        if (stroke_input_.drawing() || background_.busy()) return;  // never swap under a stroke or a job
        try {
            if (std::optional<IndexedDatabase> next = updates_.take()) adopt(std::move(*next));
            updates_.check(db_.get(), wanted_class_, session_.get(), session_options());
        } catch (const std::exception& e) {
            status_ = std::string("the grown database could not be taken in: ") + e.what();
        }
    }

    void pick_class(database::ObjectClass c) {
        wanted_class_ = c;
        updates_.source().prefer(c);
        if (session_) apply({{"op", "class"}, {"class", database::class_name(c)}});
    }

    // ---- session -------------------------------------------------------------------------
    void apply(const json& step) {
        try {
            session_->apply(step);
            status_ = "";
        } catch (const session::SessionError& e) {
            status_ = e.what();
        }
        state_changed();
    }

    void state_changed() {
        const session::SessionState& s = session_->state();
        if (replace_target_ && (*replace_target_ >= s.design.parts.size() || s.design.parts[*replace_target_].mirror_of >= 0)) replace_target_.reset();
        if (s.retrieval_pending) worker_->request(s);
        canvas_dirty_ = design_dirty_ = gallery_dirty_ = true;
        preview_.reset();
        // A scripted run says where the session is after each change, as it happens (the kill
        // trials read it to know what the autosave must hold).
        if (!o_.input.empty() && (logged_steps_ != session_->steps().size() || logged_cursor_ != session_->cursor())) {
            logged_steps_ = session_->steps().size(), logged_cursor_ = session_->cursor();
            std::printf("studio: session at step %zu of %zu\n", logged_cursor_, logged_steps_);
            std::fflush(stdout);
        }
    }

    void undo() {
        if (session_->undo()) state_changed();
    }
    void redo() {
        if (session_->redo()) state_changed();
    }

    void poll_retrieval() {
        if (!worker_) return;
        if (std::optional<RetrievalResult> r = worker_->take_result()) {
            last_retrieval_ms_ = r->ms;
            if (session_->offer_candidates(r->serial, std::move(r->candidates), r->ms)) gallery_dirty_ = true;
            else if (session_->state().retrieval_pending) worker_->request(session_->state());  // stale: ask again
        }
    }

    // The label the user is drawing: the one picked, else a guess from where the stroke lies
    // over the reference model (the part whose projected box overlaps the stroke's most).
    std::string guess_label(const std::vector<glm::vec2>& stroke) const {
        const session::SessionState& s = session_->state();
        assembly::CanvasView canvas = session::canvas_of(s);
        glm::vec2 lo(1e9f), hi(-1e9f);
        for (glm::vec2 p : stroke) {
            glm::vec2 q = canvas.to_plane(p);
            lo = glm::min(lo, q), hi = glm::max(hi, q);
        }
        std::string best = database::class_labels(s.object_class).front();
        float best_overlap = -1.0f;
        for (const database::Part& p : db_->models[s.reference_model].parts) {
            assembly::Rect r = assembly::projected_rect(p.mesh, canvas);
            glm::vec2 a = glm::max(lo, r.lo), b = glm::min(hi, r.hi);
            float overlap = std::max(0.0f, b.x - a.x) * std::max(0.0f, b.y - a.y);
            // A stroke inside no part: the nearest part's centre wins.
            if (overlap <= 0.0f) overlap = -glm::distance(0.5f * (lo + hi), r.centre()) * 1e-3f;
            if (overlap > best_overlap) best_overlap = overlap, best = p.label;
        }
        return best;
    }

    void finish_stroke(std::vector<glm::vec2> stroke) {
        if (stroke.size() < 2) return;
        if (session_->state().label.empty()) apply({{"op", "label"}, {"label", guess_label(stroke)}});
        json pts = json::array();
        for (glm::vec2 p : stroke) pts.push_back({p.x, p.y});
        apply({{"op", "stroke"}, {"points", pts}});
        stroke_ended_ = Clock::now();
        canvas_dirty_ = false;  // the stroke is already on the canvas; nothing to redraw
    }

    // The pointer events since the last frame, in order, on the canvas laid out last frame.
    void handle_pointer_events() {
        std::vector<PointerEvent> events = pointer_.take();
        if (!session_) return;
        for (StrokeAction& a : stroke_input_.feed(events, canvas_area_, eraser_)) {
            switch (a.kind) {
                case StrokeAction::Kind::Segment:  // drawn into the canvas texture as it comes
                    stamp_segment(canvas_tex_->pixels(), kCanvas, kCanvas, a.a, a.b, 1.4f, kStrokeColor);
                    canvas_tex_->mark_dirty();
                    break;
                case StrokeAction::Kind::Finished: finish_stroke(std::move(a.points)); break;
                case StrokeAction::Kind::Erase: erase_near(a.a); break;
            }
        }
    }

    void erase_near(glm::vec2 p) {
        const auto& strokes = session_->state().sketch.strokes;
        int best = -1;
        float best_d = 12.0f;
        for (size_t i = 0; i < strokes.size(); ++i)
            for (glm::vec2 q : strokes[i].points)
                if (float d = glm::distance(p, q); d < best_d) best_d = d, best = int(i);
        if (best >= 0) apply({{"op", "erase_stroke"}, {"index", best}});
    }

    void choose_candidate(size_t i) {
        const session::SessionState& s = session_->state();
        if (i >= s.candidates.size()) return;
        const retrieval::PartRef& p = s.candidates[i].part;
        auto t0 = Clock::now();
        json step = {{"op", "choose"}, {"rank", i}, {"part", {{"model", db_->models[p.model].name}, {"part", p.part}}}};
        if (replace_target_) step["op"] = "replace", step["index"] = *replace_target_;
        replace_target_.reset();
        apply(step);
        last_assembly_ms_ = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
    }

    void accept_suggestion(size_t i) {
        const session::SessionState& s = session_->state();
        if (i >= s.suggestions.size()) return;
        const retrieval::PartRef& p = s.suggestions[i];
        auto t0 = Clock::now();
        apply({{"op", "suggestion"}, {"index", i}, {"part", {{"model", db_->models[p.model].name}, {"part", p.part}}}});
        last_assembly_ms_ = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
    }

    // Export, save and open run on the background task with copies of what they need; the
    // status line says what is running (background_task.h).
    void export_design() {
        if (session_->state().design.parts.empty()) {
            status_ = "nothing to export yet";
            return;
        }
        // On the worker the CPU paints (the Vulkan renderer belongs to the UI thread).
        background_.start("exporting", [this, db = db_, state = session_->state(), dir = o_.out_dir, outlines = outlines_]() -> BackgroundTask::Completion {
            render::OutlinedPainter outlined(render::cpu_painter());
            session::export_all(*db, state, dir, "studio-design", outlines ? static_cast<render::ShadedPainter&>(outlined) : render::cpu_painter());
            return [this, dir] { status_ = "exported " + (dir / "studio-design").string() + ".{glb,gltf,obj,png}"; };
        });
    }

    // Opens a saved session (the one this studio saves, or --session): replayed into a fresh
    // session; on failure the message says why and names the autosave to open instead.
    // `now`: on this thread (at start-up, before the first frame).
    void open_session(const std::filesystem::path& path, bool now = false) {
        auto adopt_session = [this, path](session::Session loaded) {
            worker_.reset();  // joins: nothing may use the old session's encoder while it goes
            *session_ = std::move(loaded);
            worker_ = std::make_unique<RetrievalWorker>(*session_);
            status_ = "opened " + path.string();
            state_changed();
        };
        if (now) {
            try {
                adopt_session(session::Session::load(path, *index_, session_options()));
            } catch (const std::exception& e) {
                status_ = e.what();
            }
            return;
        }
        // The replay runs on the worker against the index of now; the database does not move on
        // while a job runs (update_database waits for the background task).
        background_.start("opening " + path.filename().string(),
                          [this, path, index = index_.get(), options = session_options(), adopt_session]() -> BackgroundTask::Completion {
                              try {
                                  auto loaded = std::make_shared<session::Session>(session::Session::load(path, *index, options));
                                  return [loaded, adopt_session] { adopt_session(std::move(*loaded)); };
                              } catch (const std::exception& e) {
                                  return [this, message = std::string(e.what())] { status_ = message; };
                              }
                          });
    }

    void save_session() {
        const std::filesystem::path path = o_.out_dir / "studio-session.json";
        background_.start("saving", [this, path, text = session_->to_json_text()]() -> BackgroundTask::Completion {
            io::write_file_atomically(path, text);
            return [this, path] { status_ = "saved " + path.string(); };
        });
    }

    void shortcut(int key, int mods) {
        if (!session_) {  // the waiting screen: only quitting
            if (key == GLFW_KEY_ESCAPE) quit_ = true;
            return;
        }
        bool ctrl = (mods & GLFW_MOD_CONTROL) != 0, shift = (mods & GLFW_MOD_SHIFT) != 0;
        if (ctrl && key == GLFW_KEY_Z && !shift) undo();
        else if (ctrl && (key == GLFW_KEY_Y || (key == GLFW_KEY_Z && shift))) redo();
        else if (ctrl && key == GLFW_KEY_S) save_session();
        else if (ctrl && key == GLFW_KEY_O) open_session(o_.out_dir / "studio-session.json");
        else if (ctrl && key == GLFW_KEY_E) export_design();
        else if (key == GLFW_KEY_E) eraser_ = !eraser_;
        else if (key == GLFW_KEY_C) apply({{"op", "clear_sketch"}});
        else if (key == GLFW_KEY_F1) help_ = !help_;
        else if (key == GLFW_KEY_ESCAPE) quit_ = true;
        else if (key >= GLFW_KEY_1 && key <= GLFW_KEY_9) {
            size_t i = size_t(key - GLFW_KEY_1);
            if (!session_->state().candidates.empty()) choose_candidate(i);
            else accept_suggestion(i);
        }
    }

    void script_shortcut(const std::string& name) {
        std::string k = name;
        int mods = 0;
        if (k.rfind("ctrl+", 0) == 0) mods |= GLFW_MOD_CONTROL, k = k.substr(5);
        if (k.rfind("shift+", 0) == 0) mods |= GLFW_MOD_SHIFT, k = k.substr(6);
        static const std::map<std::string, int> keys = {{"z", GLFW_KEY_Z}, {"y", GLFW_KEY_Y}, {"s", GLFW_KEY_S}, {"e", GLFW_KEY_E},
                                                       {"c", GLFW_KEY_C}, {"o", GLFW_KEY_O}, {"f1", GLFW_KEY_F1}, {"escape", GLFW_KEY_ESCAPE}};
        if (k.size() == 1 && k[0] >= '1' && k[0] <= '9') return shortcut(GLFW_KEY_1 + (k[0] - '1'), mods);
        auto it = keys.find(k);
        if (it == keys.end()) throw std::runtime_error("unknown key '" + name + "'");
        shortcut(it->second, mods);
    }

    // ---- pictures --------------------------------------------------------------------------
    void redraw_canvas() {
        const session::SessionState& s = session_->state();
        assembly::CanvasView canvas = session::canvas_of(s);
        if (shadow_key_ != std::make_tuple(s.reference_model, s.azimuth, s.elevation)) {
            geometry::Mesh reference;
            for (const database::Part& p : db_->models[s.reference_model].parts) geometry::append(reference, p.mesh);
            shadow_ = session::canvas_line_drawing(reference, canvas);
            shadow_key_ = {s.reference_model, s.azimuth, s.elevation};
        }
        geometry::Mesh placed;
        for (const assembly::PlacedPart& p : s.design.parts) geometry::append(placed, p.mesh);
        features::LineImage design = session::canvas_line_drawing(placed, canvas);
        uint8_t* px = canvas_tex_->pixels();
        for (int y = 0; y < kCanvas; ++y)
            for (int x = 0; x < kCanvas; ++x) {
                uint8_t* p = px + (size_t(y) * kCanvas + size_t(x)) * 4;
                uint8_t v = shadow_.at(x, y) ? 205 : 255;
                p[0] = p[1] = p[2] = v;
                p[3] = 255;
                if (design.at(x, y)) p[0] = 120, p[1] = 130, p[2] = 150;
            }
        for (const features::Stroke& st : s.sketch.strokes)
            for (size_t i = 1; i < st.points.size(); ++i) stamp_segment(px, kCanvas, kCanvas, st.points[i - 1], st.points[i], 1.4f, kStrokeColor);
        canvas_tex_->mark_dirty();
    }

    void redraw_design() {
        const session::SessionState& s = session_->state();
        assembly::CanvasView view = assembly::canvas_view(s.azimuth + orbit_.x, std::clamp(s.elevation + orbit_.y, -89.0f, 89.0f), kCanvas);
        view.half_extent /= zoom_;
        const assembly::Design& d = preview_ ? *preview_ : s.design;
        glm::vec3 centre = pan_.x * view.frame.right + pan_.y * view.frame.up;
        // session::render_design_shaded's picture, drawn with Vulkan in this frame.
        // The hovered candidate (the parts the preview adds) stands out in a light gold.
        render::ShadedPicture picture{{}, view.frame, centre, view.half_extent, outlines_};
        for (size_t i = 0; i < d.parts.size(); ++i) {
            glm::vec3 colour = render::label_color(d.parts[i].label);
            if (preview_ && i >= preview_first_new_) colour = glm::mix(colour, glm::vec3(1.0f, 0.86f, 0.35f), 0.6f);
            picture.meshes.push_back({&d.parts[i].mesh, colour});
        }
        design_pictures_ = {std::move(picture)};
    }

    void redraw_gallery() {
        const session::SessionState& s = session_->state();
        contours::ViewFrame frame = session::canvas_of(s).frame;
        // Each candidate (or suggestion) in its tile of the atlas, drawn in this frame.
        thumb_pictures_.emplace();
        for (size_t i = 0; i < size_t(kThumbs); ++i) {
            const database::Part* part = nullptr;
            if (!s.candidates.empty() && i < s.candidates.size()) part = &db_->models[s.candidates[i].part.model].parts[s.candidates[i].part.part];
            else if (s.candidates.empty() && i < s.suggestions.size()) part = &db_->models[s.suggestions[i].model].parts[s.suggestions[i].part];
            if (!part) break;
            thumb_pictures_->push_back(render::shaded_framing({{&part->mesh, render::label_color(part->label)}}, frame));
            thumb_pictures_->back().outlines = outlines_;
        }
    }

    // Hovering a candidate shows it assembled into the design, without changing the session.
    void preview(std::optional<size_t> hovered) {
        if (hovered == preview_index_) return;
        preview_index_ = hovered;
        preview_.reset();
        const session::SessionState& s = session_->state();
        // The hover was seen when the panel was drawn; a click in the same frame (run first)
        // may have replaced the list since, with fewer entries.
        const size_t shown = !s.candidates.empty() ? s.candidates.size() : s.suggestions.size();
        if (hovered && *hovered >= shown) hovered.reset();
        if (hovered) {
            retrieval::PartRef p = !s.candidates.empty() ? s.candidates[*hovered].part : s.suggestions[*hovered];
            preview_ = s.design;
            std::optional<assembly::Rect> rect = !s.candidates.empty() ? assembly::sketch_rect(s.sketch, session::canvas_of(s)) : std::nullopt;
            if (replace_target_ && !s.candidates.empty()) {  // as the replace step will do it
                if (!rect) rect = assembly::projected_rect(s.design.parts[*replace_target_].mesh, session::canvas_of(s));
                assembly::remove_part(*preview_, *replace_target_);
            }
            preview_first_new_ = preview_->parts.size();
            assembly::add_part(*preview_, db_->models, {p.model, p.part}, session::canvas_of(s), rect);
        }
        design_dirty_ = true;
    }

    // ---- frame -----------------------------------------------------------------------------
    void frame() {
        auto t0 = Clock::now();
        for (const std::string& error : background_.poll()) status_ = error;
        handle_pointer_events();
        update_database();
        poll_retrieval();
        ImGui_ImplVulkan_NewFrame();
        ImGui_ImplGlfw_NewFrame();
        play_script();
        ImGui::NewFrame();
        build_ui();
        ImGui::Render();
        std::vector<std::function<void()>> actions = std::move(deferred_);
        deferred_.clear();
        for (auto& a : actions) a();
        if (canvas_dirty_ && session_) redraw_canvas(), canvas_dirty_ = false;
        if (design_dirty_ && session_) redraw_design(), design_dirty_ = false;
        if (gallery_dirty_ && session_) {
            redraw_gallery();
            gallery_dirty_ = false;
            // From the end of a stroke to its candidates on screen (this frame shows them).
            if (stroke_ended_ && !session_->state().candidates.empty()) {
                gallery_ms_.push_back(std::chrono::duration<double, std::milli>(Clock::now() - *stroke_ended_).count());
                stroke_ended_.reset();
            }
        }
        std::filesystem::path shot = pending_screenshot_;
        pending_screenshot_.clear();
        bool drawn = vk_.draw(
            [&](VkCommandBuffer cmd) {
                canvas_tex_->record_upload(cmd);
                // The pictures redrawn this frame; meshes they reference live until it is recorded.
                if (design_pictures_) design_panel_->draw(cmd, *design_pictures_), design_pictures_.reset();
                if (thumb_pictures_) thumbs_->draw(cmd, *thumb_pictures_), thumb_pictures_.reset();
            },
            [&](VkCommandBuffer cmd) {
                images_->begin_frame(cmd);
                ImGui_ImplVulkan_RenderDrawData(ImGui::GetDrawData(), cmd);
            },
            shot);
        if (!drawn && !shot.empty()) pending_screenshot_ = shot;  // minimised: take it when there is a frame again
        // Minimised: pictures not drawn are made again for the next frame drawn (their meshes may be gone by then).
        if (design_pictures_) design_pictures_.reset(), design_dirty_ = true;
        if (thumb_pictures_) thumb_pictures_.reset(), gallery_dirty_ = true;
        if (!drawn) glfwWaitEventsTimeout(0.05);
        ++frames_;
        if (frames_ == kWarmUpFrames) rss_after_warmup_mb_ = resident_mb(), blocks_after_warmup_ = gpu::live_device_allocations();
        // --slow-frames: a frame at least this long, as on a loaded machine.
        if (o_.slow_frame_ms > 0) std::this_thread::sleep_until(t0 + std::chrono::milliseconds(o_.slow_frame_ms));
        double ms = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
        frame_ms_.push_back(ms);
        recent_ms_.push_back(ms);
        if (recent_ms_.size() > 120) recent_ms_.pop_front();
    }

    void register_widget(const std::string& name) { widgets_[name] = {ImGui::GetItemRectMin(), ImGui::GetItemRectMax()}; }

    // Widgets only queue what they do (later()); it runs after the frame's UI is built, so no
    // step changes the session while the UI still reads the state it started from.
    void later(std::function<void()> action) { deferred_.push_back(std::move(action)); }

    // Whether the index in use has words for c's class group.
    bool covers(database::ObjectClass c) const {
        if (!index_) return false;
        for (uint32_t id = 0; id < index_->part_count(); ++id)
            if (database::class_group(db_->models[index_->part(id).model].object_class) == database::class_group(c)) return index_->described(id);
        return false;
    }

    // Before the first class group is usable: the build's progress, and which class to start with.
    void build_waiting_ui() {
        ImGuiIO& io = ImGui::GetIO();
        const database::BuildStatus st = updates_.source().status();
        ImGui::SetNextWindowPos({io.DisplaySize.x * 0.5f - 260, io.DisplaySize.y * 0.5f - 150});
        ImGui::SetNextWindowSize({520, 300});
        ImGui::Begin("preparing the default database", nullptr, ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoSavedSettings);
        ImGui::TextWrapped("First run: s2d draws every part of its 300 models from 169 views. Sketching opens as soon as the class "
                           "you start with is drawn (its group: chairs and tables, airplanes and birds, vases, lamps); the rest "
                           "goes on while you work, and a later run opens at once.");
        ImGui::Separator();
        ImGui::Text("now: %s", st.stage.c_str());
        if (st.total > 0) ImGui::ProgressBar(float(st.done) / float(st.total), {-1, 0}, (std::to_string(st.done) + " / " + std::to_string(st.total)).c_str());
        if (!st.error.empty()) ImGui::TextColored({0.8f, 0.1f, 0.1f, 1.0f}, "the build failed: %s", st.error.c_str());
        ImGui::TextUnformatted("start with:");
        for (database::ObjectClass c : database::kAllClasses) {
            std::string name = database::class_name(c);
            ImGui::SameLine();
            bool current = c == wanted_class_;
            if (current) ImGui::PushStyleColor(ImGuiCol_Button, ImVec4(0.2f, 0.5f, 0.9f, 1.0f));
            if (ImGui::Button((name + "##start").c_str())) later([this, c] { pick_class(c); });
            if (current) ImGui::PopStyleColor();
            register_widget("class:" + name);
        }
        for (database::ObjectClass c : database::kAllClasses) {
            auto it = st.classes.find(c);
            float f = it == st.classes.end() || it->second.parts == 0 ? 0.0f : float(it->second.described) / float(it->second.parts);
            ImGui::ProgressBar(f, {-1, 0}, database::class_progress_text(st, c, false).c_str());
        }
        ImGui::End();
    }

    void build_ui() {
        if (!session_) return build_waiting_ui();
        const session::SessionState& s = session_->state();
        ImGuiIO& io = ImGui::GetIO();
        const float W = io.DisplaySize.x, H = io.DisplaySize.y;
        const ImGuiWindowFlags fixed = ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
                                       ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoBringToFrontOnFocus;
        // Toolbar.
        ImGui::SetNextWindowPos({0, 0});
        ImGui::SetNextWindowSize({W, 64});
        ImGui::Begin("toolbar", nullptr, fixed | ImGuiWindowFlags_NoTitleBar);
        const database::BuildStatus building = updates_.source().status();
        for (database::ObjectClass c : database::kAllClasses) {
            std::string name = database::class_name(c);
            bool current = s.has_class && s.object_class == c;
            // A class still building shows how far it is ("airplane 40%"); its id stays its name.
            std::string text = database::class_progress_text(building, c, covers(c)) + "##" + name;
            if (current) ImGui::PushStyleColor(ImGuiCol_Button, ImVec4(0.2f, 0.5f, 0.9f, 1.0f));
            if (ImGui::Button(text.c_str())) later([this, c] { pick_class(c); });
            if (current) ImGui::PopStyleColor();
            register_widget("class:" + name);
            ImGui::SameLine();
        }
        ImGui::TextUnformatted("  drawing:");
        for (const std::string& label : database::class_labels(s.object_class)) {
            ImGui::SameLine();
            bool current = s.label == label;
            if (current) ImGui::PushStyleColor(ImGuiCol_Button, ImVec4(0.2f, 0.6f, 0.3f, 1.0f));
            if (ImGui::SmallButton(label.c_str())) later([this, label] { apply({{"op", "label"}, {"label", label}}); });
            if (current) ImGui::PopStyleColor();
            register_widget("label:" + label);
        }
        if (ImGui::Button("undo")) later([this] { undo(); });
        register_widget("undo");
        ImGui::SameLine();
        if (ImGui::Button("redo")) later([this] { redo(); });
        register_widget("redo");
        ImGui::SameLine();
        if (ImGui::Button("clear")) later([this] { apply({{"op", "clear_sketch"}}); });
        register_widget("clear");
        ImGui::SameLine();
        if (ImGui::Checkbox("eraser", &eraser_)) {}
        register_widget("eraser");
        ImGui::SameLine();
        if (ImGui::Checkbox("outlines", &outlines_)) design_dirty_ = gallery_dirty_ = true;
        register_widget("outlines");
        ImGui::SameLine();
        ImGui::SetNextItemWidth(110);
        float l1 = float(s.lambda1), l2 = float(s.lambda2);
        bool changed = ImGui::SliderFloat("lambda1", &l1, 0.0f, 1.0f, "%.2f");
        bool released1 = ImGui::IsItemDeactivatedAfterEdit();
        ImGui::SameLine();
        ImGui::SetNextItemWidth(110);
        changed |= ImGui::SliderFloat("lambda2", &l2, 0.0f, 1.0f, "%.2f");
        bool released2 = ImGui::IsItemDeactivatedAfterEdit();
        if (changed) pending_lambdas_ = {l1, l2};
        if ((released1 || released2) && pending_lambdas_)
            later([this, l = *pending_lambdas_] { apply({{"op", "lambda"}, {"lambda1", l.x}, {"lambda2", l.y}}); }), pending_lambdas_.reset();
        ImGui::SameLine();
        ImGui::SetNextItemWidth(90);
        int top = int(s.top);
        ImGui::SliderInt("top", &top, 4, 12);
        if (ImGui::IsItemDeactivatedAfterEdit() && size_t(top) != s.top) later([this, top] { apply({{"op", "top"}, {"top", top}}); });
        ImGui::SameLine();
        if (ImGui::Button("save session")) later([this] { save_session(); });
        register_widget("save");
        ImGui::SameLine();
        if (ImGui::Button("export")) later([this] { export_design(); });
        register_widget("export");
        ImGui::SameLine();
        if (ImGui::Button("open session")) later([this] { open_session(o_.out_dir / "studio-session.json"); });
        register_widget("open");
        ImGui::SameLine();
        if (ImGui::Button("help (F1)")) help_ = !help_;
        register_widget("help");
        if (recovered_) {
            ImGui::SameLine();
            const std::string text = "restore unsaved session (" + std::to_string(recovered_->steps) + " steps)";
            if (ImGui::Button(text.c_str())) later([this] { open_session(recovered_->path), recovered_.reset(); });
            register_widget("restore");
        }
        ImGui::End();

        const float top_y = 68, panel = float(kCanvas);
        // Canvas.
        ImGui::SetNextWindowPos({4, top_y});
        ImGui::SetNextWindowSize({panel + 16, panel + 40});
        ImGui::Begin("canvas (sketch here)", nullptr, fixed);
        ImVec2 origin = ImGui::GetCursorScreenPos();
        images_->image(canvas_tex_->shown(), {panel, panel});
        register_widget("canvas");
        canvas_origin_ = origin;
        canvas_area_ = {{origin.x, origin.y}, panel, !help_};  // strokes come from events (handle_pointer_events)
        ImGui::End();

        // Design.
        ImGui::SetNextWindowPos({panel + 24, top_y});
        ImGui::SetNextWindowSize({panel + 16, panel + 40});
        ImGui::Begin("design (drag to orbit, wheel to zoom)", nullptr, fixed);
        images_->image(design_panel_->tile(0), {panel, panel});
        register_widget("design");
        if (ImGui::IsItemHovered() && io.MouseWheel != 0.0f) zoom_ = std::clamp(zoom_ * std::pow(1.1f, io.MouseWheel), 0.5f, 4.0f), design_dirty_ = true;
        if (ImGui::IsItemHovered() && ImGui::IsMouseClicked(0)) orbiting_ = true;
        // Right or middle drag pans (the view of the design only; the session's view is unchanged).
        if (ImGui::IsItemHovered() && (io.MouseDown[1] || io.MouseDown[2]) && (io.MouseDelta.x != 0.0f || io.MouseDelta.y != 0.0f)) {
            float units_per_pixel = 2.0f * assembly::CanvasView{}.half_extent / zoom_ / panel;
            pan_ += glm::vec2(-io.MouseDelta.x, io.MouseDelta.y) * units_per_pixel;
            design_dirty_ = true;
        }
        if (orbiting_ && io.MouseDown[0]) {
            if (io.MouseDelta.x != 0.0f || io.MouseDelta.y != 0.0f) orbit_ += glm::vec2(io.MouseDelta.x, io.MouseDelta.y) * 0.4f, design_dirty_ = true;
        }
        if (orbiting_ && !io.MouseDown[0]) {
            orbiting_ = false;
            if (orbit_ != glm::vec2(0.0f)) {
                float az = std::fmod(s.azimuth + orbit_.x + 360.0f, 360.0f), el = std::clamp(s.elevation + orbit_.y, -89.0f, 89.0f);
                orbit_ = glm::vec2(0.0f);
                later([this, az, el] { apply({{"op", "view"}, {"azimuth", std::round(az)}, {"elevation", std::round(el)}}); });
            }
        }
        ImGui::End();

        // Gallery.
        const session::SessionState& st = s;
        bool candidates = !st.candidates.empty();
        size_t n = std::min<size_t>(kThumbs, candidates ? st.candidates.size() : st.suggestions.size());
        ImGui::SetNextWindowPos({2 * panel + 44, top_y});
        ImGui::SetNextWindowSize({std::max(W - 2 * panel - 48, 2.0f * kThumb + 40), panel + 40});
        ImGui::Begin(candidates ? "candidates (click to place)" : "suggestions (click to add)", nullptr, fixed);
        if (st.retrieval_pending || worker_->busy()) ImGui::TextUnformatted("retrieving...");
        std::optional<size_t> hover;
        for (size_t i = 0; i < n; ++i) {
            ImGui::PushID(int(i));
            ImGui::BeginGroup();
            bool clicked = images_->image_button("thumb", thumbs_->tile(i), {float(kThumb), float(kThumb)});
            register_widget((candidates ? "candidate:" : "suggestion:") + std::to_string(i));
            if (ImGui::IsItemHovered()) hover = i;
            if (candidates) ImGui::Text("%zu  %.3f", i + 1, st.candidates[i].score);
            else ImGui::Text("%zu  %s", i + 1, db_->models[st.suggestions[i].model].parts[st.suggestions[i].part].label.c_str());
            ImGui::EndGroup();
            ImGui::PopID();
            if (i % 2 == 0) ImGui::SameLine();
            if (clicked) later([this, i, candidates] {
                preview_index_.reset();
                if (candidates) choose_candidate(i);
                else accept_suggestion(i);
            });
        }
        ImGui::End();
        if (!stroke_input_.drawing() && !orbiting_) later([this, hover] { preview(hover); });

        // Design parts: removal.
        ImGui::SetNextWindowPos({4, top_y + panel + 44});
        ImGui::SetNextWindowSize({2 * panel + 36, std::max(H - top_y - panel - 70, 40.0f)});
        ImGui::Begin("parts", nullptr, fixed | ImGuiWindowFlags_NoTitleBar);
        ImGui::Text("design: %zu parts", st.design.parts.size());
        for (size_t i = 0; i < st.design.parts.size(); ++i) {
            const assembly::PlacedPart& p = st.design.parts[i];
            if (p.mirror_of >= 0) continue;
            ImGui::SameLine();
            std::string label = "x " + p.label + "##" + std::to_string(i);
            if (ImGui::SmallButton(label.c_str())) later([this, i] { apply({{"op", "remove"}, {"index", i}}); });
            register_widget("remove:" + std::to_string(i));
            // Replace: pick the part, sketch its new shape (or not), click a candidate.
            ImGui::SameLine();
            const bool picked = replace_target_ == i;
            if (picked) ImGui::PushStyleColor(ImGuiCol_Button, ImVec4(0.95f, 0.75f, 0.25f, 1.0f));
            std::string swap = "replace " + p.label + "##r" + std::to_string(i);
            if (ImGui::SmallButton(swap.c_str())) later([this, i, picked, part_label = p.label] {
                if (picked) return replace_target_.reset();
                replace_target_ = i;
                apply({{"op", "label"}, {"label", part_label}});
            });
            if (picked) ImGui::PopStyleColor();
            register_widget("replace:" + std::to_string(i));
        }
        ImGui::End();

        // Status line.
        std::vector<double> recent(recent_ms_.begin(), recent_ms_.end());
        std::sort(recent.begin(), recent.end());
        double median = recent.empty() ? 0.0 : recent[recent.size() / 2];
        ImGui::SetNextWindowPos({0, H - 24});
        ImGui::SetNextWindowSize({W, 24});
        ImGui::Begin("status", nullptr, fixed | ImGuiWindowFlags_NoTitleBar);
        std::string note = status_.empty() ? (eraser_ ? "eraser on" : "") : status_;
        if (background_.busy()) note += std::string(note.empty() ? "" : " | ") + background_.what() + "...";
        if (replace_target_ && *replace_target_ < st.design.parts.size())
            note += std::string(note.empty() ? "" : " | ") + "replacing the " + st.design.parts[*replace_target_].label + ": sketch it anew (or not) and click a candidate";
        if (!building.complete) {
            note += std::string(note.empty() ? "" : " | ") + "building: " + building.stage;
            if (building.total) note += " " + std::to_string(building.done) + "/" + std::to_string(building.total);
            if (st.has_class && !covers(st.object_class))
                note += std::string(" | ") + database::class_group_name(database::class_group(st.object_class)) + ": candidates once drawn";
        }
        ImGui::Text("frame %.1f ms | retrieval %.1f ms | assembly %.1f ms | %zu strokes | step %zu of %zu | %s", median, last_retrieval_ms_,
                    last_assembly_ms_, st.sketch.strokes.size(), session_->cursor(), session_->steps().size(), note.c_str());
        ImGui::End();

        if (help_) {
            ImGui::SetNextWindowPos({W * 0.5f - 200, H * 0.5f - 130}, ImGuiCond_Appearing);
            ImGui::Begin("help", &help_, ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoSavedSettings);
            ImGui::TextUnformatted(
                "Pick a class, then sketch a part over the grey reference drawing.\n"
                "The gallery fills with candidates as you draw; click one to place it.\n"
                "After a placement the gallery suggests parts to add next.\n\n"
                "Ctrl+Z undo          Ctrl+Y or Ctrl+Shift+Z redo\n"
                "E  eraser on/off     C  clear the sketch\n"
                "1-9  choose candidate or suggestion N\n"
                "Ctrl+S  save session Ctrl+O  open the saved session\n"
                "Ctrl+E  export glb/gltf/OBJ/PNG\n"
                "Drag the design to orbit (the canvas turns with it), wheel to zoom,\n"
                "right or middle drag to pan.\n"
                "F1  this help        Esc  quit");
            ImGui::End();
        }
    }

    // ---- scripted input -------------------------------------------------------------------
    void play_script() {
        ImGuiIO& io = ImGui::GetIO();
        if (script_.empty() && synthetic_.empty()) return;
        if (synthetic_.empty()) {
            if (script_pos_ >= script_.size()) return;
            if (!expand(script_[script_pos_])) return;  // still waiting
            ++script_pos_;
            if (synthetic_.empty()) return;
        }
        // One synthetic mouse state per frame, overriding the platform's; the canvas gets it as
        // the events GLFW would have sent.
        MouseState m = synthetic_.front();
        synthetic_.pop_front();
        io.MousePos = {m.pos.x, m.pos.y};
        io.MouseDown[0] = m.down;
        if (m.pos != synthetic_last_.pos) pointer_.push({PointerEvent::Kind::Move, m.pos});
        if (m.down != synthetic_last_.down) pointer_.push({m.down ? PointerEvent::Kind::Press : PointerEvent::Kind::Release, m.pos});
        synthetic_last_ = m;
    }

    struct MouseState {
        glm::vec2 pos;
        bool down;
    };

    // Turns a script event into frames of mouse states, or acts on it; false while waiting.
    bool expand(const InputEvent& e) {
        // On the waiting screen (the database still building) only clicks, pauses, pictures
        // and window events can happen; the rest waits for the session.
        const bool needs_session = e.kind == InputEvent::Kind::Draw || e.kind == InputEvent::Kind::TimedStrokes || e.kind == InputEvent::Kind::DragDesign ||
                                   e.kind == InputEvent::Kind::Key || e.kind == InputEvent::Kind::Wait;
        if (!session_ && needs_session) return false;
        try {
            switch (e.kind) {
                case InputEvent::Kind::Hover: {
                    auto it = widgets_.find(e.name);
                    if (it == widgets_.end()) {
                        if (!session_ || ++wait_frames_ < 120) return false;
                        throw std::runtime_error("no widget named '" + e.name + "'");
                    }
                    wait_frames_ = 0;
                    for (int i = 0; i < 10; ++i) synthetic_.push_back({{it->second.centre().x, it->second.centre().y}, false});
                    return true;
                }
                case InputEvent::Kind::Click: {
                    auto it = widgets_.find(e.name);
                    if (it == widgets_.end()) {
                        if (!session_) return false;  // the studio's widgets come with the session
                        if (++wait_frames_ < 120) return false;  // the widget may appear in a frame or two
                        throw std::runtime_error("no widget named '" + e.name + "'");
                    }
                    wait_frames_ = 0;
                    glm::vec2 c(it->second.centre().x, it->second.centre().y);
                    synthetic_.push_back({c, false});
                    synthetic_.push_back({c, true});
                    synthetic_.push_back({c, false});
                    synthetic_.push_back({c + glm::vec2(0.0f, 0.0f), false});
                    return true;
                }
                case InputEvent::Kind::Draw: {
                    glm::vec2 o(canvas_origin_.x, canvas_origin_.y);
                    synthetic_.push_back({o + e.points.front(), false});
                    for (glm::vec2 p : e.points) synthetic_.push_back({o + p, true});
                    synthetic_.push_back({o + e.points.back(), false});
                    return true;
                }
                case InputEvent::Kind::TimedStrokes: {
                    // Started once; done when the thread has sent the last release.
                    if (!injector_.joinable()) {
                        injector_done_ = false;
                        injector_ = std::jthread([this, e, origin = canvas_area_.origin](std::stop_token stop) {
                            for (const std::vector<glm::vec2>& stroke : e.strokes) {
                                pointer_.push({PointerEvent::Kind::Move, origin + stroke.front()});
                                pointer_.push({PointerEvent::Kind::Press, origin + stroke.front()});
                                for (glm::vec2 p : stroke) {
                                    if (stop.stop_requested()) return;
                                    std::this_thread::sleep_for(std::chrono::milliseconds(e.point_ms));
                                    pointer_.push({PointerEvent::Kind::Move, origin + p});
                                }
                                pointer_.push({PointerEvent::Kind::Release, origin + stroke.back()});
                                std::this_thread::sleep_for(std::chrono::milliseconds(e.gap_ms));
                            }
                            injector_done_ = true;
                        });
                        return false;
                    }
                    if (!injector_done_) return false;
                    injector_.join();
                    return true;
                }
                case InputEvent::Kind::DragDesign: {
                    auto it = widgets_.find("design");
                    if (it == widgets_.end()) return false;
                    glm::vec2 c(it->second.centre().x, it->second.centre().y);
                    synthetic_.push_back({c, false});
                    for (int i = 0; i <= 10; ++i) synthetic_.push_back({c + e.delta * (float(i) / 10.0f), true});
                    synthetic_.push_back({c + e.delta, false});
                    return true;
                }
                case InputEvent::Kind::Key: script_shortcut(e.name); return true;
                case InputEvent::Kind::Wait: {
                    const session::SessionState& s = session_->state();
                    bool ready = !s.retrieval_pending && !worker_->busy() && !s.candidates.empty() && !gallery_dirty_;
                    if (!ready && ++wait_frames_ > 3000) throw std::runtime_error("the gallery did not fill in 3000 frames");
                    if (ready) wait_frames_ = 0;
                    return ready;
                }
                case InputEvent::Kind::WaitFrames:
                    if (++wait_frames_ < e.frames) return false;
                    wait_frames_ = 0;
                    return true;
                case InputEvent::Kind::Screenshot: pending_screenshot_ = o_.out_dir / (e.name + ".png"); return true;
                case InputEvent::Kind::Resize: glfwSetWindowSize(window_, e.size.x, e.size.y); return true;
                case InputEvent::Kind::Minimize: glfwIconifyWindow(window_); return true;
                case InputEvent::Kind::Restore: glfwRestoreWindow(window_); return true;
                case InputEvent::Kind::Quit: quit_ = true; return true;
            }
        } catch (const std::exception& ex) {
            script_error_ = o_.input.string() + ": event " + std::to_string(script_pos_ + 1) + ": " + ex.what();
            std::fprintf(stderr, "s2d studio: %s\n", script_error_.c_str());
            quit_ = true;
        }
        return true;
    }

    // ---- measurement ------------------------------------------------------------------------
    // A canvas with `bench_strokes` strokes and a design of several parts, for frame timing.
    void add_bench_content() {
        const session::SessionState& s = session_->state();
        const database::Model& ref = db_->models[s.reference_model];
        for (size_t i = 0; i < ref.parts.size() && session_->state().design.parts.size() < 6; ++i)
            if (ref.parts[i].counterpart < 0 || size_t(ref.parts[i].counterpart) > i)
                apply({{"op", "choose"}, {"rank", 0}, {"part", {{"model", ref.name}, {"part", i}}}});
        // Fill up to six parts from the class's other models.
        for (uint32_t m = 0; m < db_->models.size() && session_->state().design.parts.size() < 6; ++m) {
            const database::Model& other = db_->models[m];
            if (m == s.reference_model || other.object_class != s.object_class) continue;
            for (size_t i = 0; i < other.parts.size() && session_->state().design.parts.size() < 6; ++i)
                if (other.parts[i].counterpart < 0) apply({{"op", "choose"}, {"rank", 0}, {"part", {{"model", other.name}, {"part", i}}}});
        }
        apply({{"op", "label"}, {"label", ref.parts[0].label}});
        std::mt19937 rng(1);
        std::uniform_real_distribution<float> u(20.0f, float(kCanvas) - 20.0f);
        for (int i = 0; i < o_.bench_strokes; ++i) {
            glm::vec2 a(u(rng), u(rng));
            json pts = json::array();
            for (int k = 0; k < 12; ++k) pts.push_back({a.x + 3.0f * float(k), a.y + 8.0f * std::sin(float(k) * 0.6f)});
            session_->apply({{"op", "stroke"}, {"points", pts}});
        }
        state_changed();
    }

    void write_frame_stats() {
        if (o_.frame_stats.empty() || frame_ms_.size() < 3 || !session_) return;
        // The first frames build pictures and pipelines; leave them out.
        std::vector<double> v(frame_ms_.begin() + std::min<size_t>(frame_ms_.size() / 10, 30), frame_ms_.end());
        std::sort(v.begin(), v.end());
        auto at = [&](double q) { return v[size_t(q * double(v.size() - 1))]; };
        json j = {{"frames", v.size()},        {"median_ms", at(0.5)},
                  {"p99_ms", at(0.99)},        {"max_ms", v.back()},
                  {"fps_median", 1000.0 / at(0.5)}, {"strokes", session_->state().sketch.strokes.size()},
                  {"design_parts", session_->state().design.parts.size()}, {"width", vk_.extent().width},
                  {"height", vk_.extent().height},   {"device", context_.device_info().name},
                  {"swapchain_rebuilds", vk_.swapchain_rebuilds()}};
        // Memory over a long session: resident set and the engine's device memory blocks, after
        // the warm-up frames and at the last frame (the soak test reads them).
        if (frames_ >= kWarmUpFrames)
            j["memory"] = {{"warm_up_frames", kWarmUpFrames},         {"resident_mb_after_warm_up", rss_after_warmup_mb_},
                           {"resident_mb_at_end", resident_mb()},
                           {"session_history_mb", session_ ? double(session_->history_bytes()) / 1048576.0 : 0.0},
                           {"meshes_on_device_mb", double(shaded_.meshes().resident_bytes()) / 1048576.0},
                           {"meshes_on_device", shaded_.meshes().resident_meshes()},     {"device_blocks_after_warm_up", blocks_after_warmup_},
                           {"device_blocks_at_end", gpu::live_device_allocations()}, {"steps", session_->steps().size()}};
        if (!gallery_ms_.empty()) {
            std::vector<double> g = gallery_ms_;
            std::sort(g.begin(), g.end());
            j["gallery_after_stroke_ms"] = {{"strokes", g.size()}, {"median", g[g.size() / 2]}, {"max", g.back()}};
        }
        io::write_file_atomically(o_.frame_stats, j.dump(1) + "\n");
    }

    void init_imgui() {
        IMGUI_CHECKVERSION();
        ImGui::CreateContext();
        ImGui::GetIO().IniFilename = nullptr;
        ImGui::StyleColorsLight();
        // High-DPI screens: scale the interface by the window's content scale.
        float sx = 1.0f, sy = 1.0f;
        glfwGetWindowContentScale(window_, &sx, &sy);
        if (sx > 1.0f) {
            ImGui::GetIO().FontGlobalScale = sx;
            ImGui::GetStyle().ScaleAllSizes(sx);
        }
        ImGui_ImplGlfw_InitForVulkan(window_, true);
        VkDescriptorPoolSize sizes[] = {{VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 16}};
        VkDescriptorPoolCreateInfo pi{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
        pi.flags = VK_DESCRIPTOR_POOL_CREATE_FREE_DESCRIPTOR_SET_BIT;
        pi.maxSets = 16;
        pi.poolSizeCount = 1;
        pi.pPoolSizes = sizes;
        VkDescriptorPool pool = VK_NULL_HANDLE;
        S2D_VK_CHECK(vkCreateDescriptorPool(context_.device(), &pi, nullptr, &pool));
        imgui_pool_ = gpu::UniqueDescriptorPool(context_.device(), pool);
        ImGui_ImplVulkan_InitInfo info{};
        info.Instance = context_.instance();
        info.PhysicalDevice = context_.physical_device();
        info.Device = context_.device();
        info.QueueFamily = context_.queue_family();
        info.Queue = context_.queue();
        info.DescriptorPool = pool;
        info.MinImageCount = 2;
        info.ImageCount = std::max(2u, vk_.image_count());
        info.MSAASamples = VK_SAMPLE_COUNT_1_BIT;
        info.CheckVkResultFn = check_vk;
        ImGui_ImplVulkan_Init(&info, vk_.render_pass());
        imgui_.window = &vk_;
        context_.submit_and_wait([](VkCommandBuffer cmd) { ImGui_ImplVulkan_CreateFontsTexture(cmd); });
        ImGui_ImplVulkan_DestroyFontUploadObjects();
    }

    const StudioOptions& o_;
    GLFWwindow* window_;
    gpu::Context& context_;
    VulkanWindow vk_;
    render::ShadedRendererGpu shaded_;  // the design panel and the thumbnails
    DatabaseUpdates updates_;
    std::shared_ptr<const database::Database> db_;  // null until the first class group is usable
    std::unique_ptr<retrieval::RetrievalIndex> index_;
    database::ObjectClass wanted_class_ = database::ObjectClass::Chair;
    std::unique_ptr<session::Session> session_;  // after the index it uses: destroyed first
    std::unique_ptr<RetrievalWorker> worker_;
    BackgroundTask background_;  // destroyed before the session and the index its jobs may use
    gpu::UniqueDescriptorPool imgui_pool_;
    // Dear ImGui's backends, shut down before their descriptor pool and the window go, also
    // when the constructor throws after starting them (the destructor would not run then).
    struct ImGuiBackends {
        VulkanWindow* window = nullptr;
        ~ImGuiBackends() {
            if (!window) return;
            window->wait_idle();
            ImGui_ImplVulkan_Shutdown();
            ImGui_ImplGlfw_Shutdown();
            ImGui::DestroyContext();
        }
    } imgui_;
    std::unique_ptr<TextureSet> textures_;
    std::unique_ptr<ImagePipeline> images_;
    std::unique_ptr<Texture> canvas_tex_;
    std::unique_ptr<ShadedPanel> design_panel_, thumbs_;
    // What the next frame draws into them (set by redraw_design / redraw_gallery).
    std::optional<std::vector<render::ShadedPicture>> design_pictures_, thumb_pictures_;
    features::LineImage shadow_;
    std::tuple<uint32_t, float, float> shadow_key_{UINT32_MAX, 0.0f, 0.0f};
    bool canvas_dirty_ = true, design_dirty_ = true, gallery_dirty_ = true;
    bool outlines_ = false;  // the "outlines" checkbox: the design and thumbnails (and exports) drawn with outlines
    PointerQueue pointer_;
    StrokeInput stroke_input_;
    CanvasArea canvas_area_;
    bool orbiting_ = false, eraser_ = false, help_ = false, quit_ = false;
    glm::vec2 orbit_{0.0f}, pan_{0.0f};
    float zoom_ = 1.0f;
    std::optional<glm::vec2> pending_lambdas_;
    std::optional<assembly::Design> preview_;
    std::optional<size_t> preview_index_;
    std::optional<size_t> replace_target_;  // the design part a candidate click replaces
    size_t preview_first_new_ = 0;          // the preview's parts from here on are the hovered candidate
    ImVec2 canvas_origin_{0, 0};
    std::map<std::string, Rect> widgets_;
    std::vector<InputEvent> script_;
    size_t script_pos_ = 0;
    std::deque<MouseState> synthetic_;
    std::jthread injector_;  // timed_strokes: sends pointer events in real time
    std::atomic<bool> injector_done_ = false;
    MouseState synthetic_last_{{-1.0f, -1.0f}, false};
    int wait_frames_ = 0;
    std::string script_error_;
    std::filesystem::path pending_screenshot_;
    std::string status_;
    std::optional<session::RecoveredSession> recovered_;
    bool device_lost_ = false;
    size_t logged_steps_ = SIZE_MAX, logged_cursor_ = SIZE_MAX;  // an earlier run's unsaved session, until restored
    double last_retrieval_ms_ = 0.0, last_assembly_ms_ = 0.0;
    int frames_ = 0;
    std::vector<double> frame_ms_;
    std::vector<std::function<void()>> deferred_;
    std::optional<Clock::time_point> stroke_ended_;
    std::vector<double> gallery_ms_;  // stroke end to gallery shown
    std::deque<double> recent_ms_;
    static constexpr int kWarmUpFrames = 200;
    double rss_after_warmup_mb_ = 0.0;
    long blocks_after_warmup_ = 0;
};

}  // namespace

int run_studio(const StudioOptions& o) {
    const char* display = std::getenv("DISPLAY");
    const char* wayland = std::getenv("WAYLAND_DISPLAY");
    if ((!display || !*display) && (!wayland || !*wayland))
        throw std::runtime_error("no display (neither DISPLAY nor WAYLAND_DISPLAY is set): the studio needs a window. Without one, "
                                 "design headlessly: s2d design default --script ui/demos/demo-chair.json --out DIR");
    if (!glfwInit()) throw std::runtime_error("cannot open the display " + std::string(display ? display : wayland) + " (glfwInit failed)");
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
    if (left == 0) std::printf("studio: device memory back to its %ld blocks at exit\n", blocks_before);
    else std::fprintf(stderr, "s2d studio: %ld device memory blocks still allocated at exit (a leak)\n", left), code = code ? code : 1;
    glfwDestroyWindow(window);
    return code;
}

}  // namespace s2d::studio
