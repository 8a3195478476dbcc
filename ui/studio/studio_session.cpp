#include "ui/studio/studio_session.h"

#include <chrono>
#include <cstdio>

#include "engine/io/atomic_file.h"
#include "engine/render/shaded_cpu.h"
#include "engine/session/script.h"
#include "engine/session/gallery.h"
#include "ui/studio/bench_scene.h"

namespace s2d::studio {

using nlohmann::json;

StudioSession::StudioSession(const StudioOptions& options, std::function<void()> changed)
    : options_(options), changed_(std::move(changed)), updates_(*options.db) {}

void StudioSession::start() {
    // A run killed or crashed before it saved left its work in the autosave, which this run
    // is about to overwrite: it is kept under a name of its own and offered (restore button).
    recovered_ = session::keep_unsaved_autosave(autosave_path(), options_.out_dir / "studio-session.json");
    if (recovered_)
        std::printf("studio: the last session ended unsaved; its %zu steps are kept in %s (restore button)\n",
                    recovered_->steps, recovered_->path.string().c_str());
    // A finished database opens at once; one still building opens when the chair's group is
    // drawn (or the class picked on the waiting screen), and the window shows progress.
    options_.db->prefer(wanted_class_);
    if (std::shared_ptr<const database::Database> db = options_.db->ready_for(wanted_class_)) {
        IndexedDatabase first;
        first.db = db;
        first.index = std::make_unique<retrieval::RetrievalIndex>(*db);
        adopt(std::move(first));
    }
}

StudioSession::~StudioSession() = default;

void StudioSession::finish() {
    for (const std::string& error : background_.drain()) std::fprintf(stderr, "s2d studio: %s\n", error.c_str());
}

session::SessionOptions StudioSession::session_options() const {
    session::SessionOptions so;
    so.defer_retrieval = true;
    so.autosave = autosave_path();
    return so;
}

// The first database starts the session; a newer one (a class group finished) replaces the
// index and the session replayed on it, unless the user has moved on since the replay started
// (then it is made again).
void StudioSession::adopt(IndexedDatabase next) {
    if (!session_) {
        db_ = std::move(next.db);
        index_ = std::move(next.index);
        session_ = std::make_unique<session::Session>(*index_, session_options());
        worker_ = std::make_unique<RetrievalWorker>(*session_);
        if (!options_.session.empty()) open_session(options_.session, true);
        if (options_.session.empty() || session_->steps().empty())
            apply({{"op", "class"}, {"class", database::class_name(wanted_class_)}});
        if (options_.bench_strokes > 0) {
            try {
                add_bench_scene(*session_, options_.bench_strokes);
            } catch (const session::SessionError& e) {
                status_ = e.what();
            }
            changed();
        }
        return;
    }
    if (next.steps != session_->steps() || next.cursor != session_->cursor()) return;
    worker_.reset();  // joins: nothing may use the old session's encoder while it goes
    session_ = std::move(next.session);
    index_ = std::move(next.index);  // after the session that used it
    db_ = std::move(next.db);
    worker_ = std::make_unique<RetrievalWorker>(*session_);
    changed();
}

void StudioSession::changed() {
    if (session_->state().retrieval_pending) worker_->request(session_->state());
    changed_();
}

void StudioSession::poll_database() {
    try {
        if (std::optional<IndexedDatabase> next = updates_.take()) adopt(std::move(*next));
        updates_.check(db_.get(), wanted_class_, session_.get(), session_options());
    } catch (const std::exception& e) {
        status_ = std::string("the grown database could not be taken in: ") + e.what();
    }
}

bool StudioSession::poll(bool drawing) {
    for (const std::string& error : background_.poll()) status_ = error;
    if (!drawing && !background_.busy()) poll_database();  // never swap under a stroke or a job
    if (!worker_) return false;
    std::optional<RetrievalResult> r = worker_->take_result();
    if (!r) return false;
    last_retrieval_ms_ = r->ms;
    if (session_->offer_candidates(r->serial, std::move(r->candidates), r->ms)) return true;
    if (session_->state().retrieval_pending) worker_->request(session_->state());  // stale: ask again
    return false;
}

void StudioSession::pick_class(database::ObjectClass c) {
    wanted_class_ = c;
    updates_.source().prefer(c);
    if (session_) apply({{"op", "class"}, {"class", database::class_name(c)}});
}

void StudioSession::apply(const json& step) {
    try {
        session_->apply(step);
        status_ = "";
    } catch (const session::SessionError& e) {
        status_ = e.what();
    }
    changed();
}

void StudioSession::undo() {
    if (session_->undo()) changed();
}

void StudioSession::redo() {
    if (session_->redo()) changed();
}

void StudioSession::choose_entry(size_t i, std::optional<size_t> replacing) {
    const session::Gallery gallery = session::gallery_of(*db_, session_->state(), SIZE_MAX);
    if (i >= gallery.entries.size()) return;
    const retrieval::PartRef p = gallery.entries[i].ref;
    const json part = {{"model", db_->models[p.model].name}, {"part", p.part}};
    const auto t0 = std::chrono::steady_clock::now();
    if (!gallery.candidates)
        apply({{"op", "suggestion"}, {"index", i}, {"part", part}});
    else if (replacing)
        apply({{"op", "replace"}, {"rank", i}, {"part", part}, {"index", *replacing}});
    else
        apply({{"op", "choose"}, {"rank", i}, {"part", part}});
    last_assembly_ms_ = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

// Export, save and open run on the background task with copies of what they need; the status
// line says what is running (background_task.h).
void StudioSession::export_design(bool outlines) {
    if (session_->state().design.parts.empty()) {
        status_ = "nothing to export yet";
        return;
    }
    // On the worker the CPU paints (the Vulkan renderer belongs to the UI thread).
    background_.start(
        "exporting",
        [this, db = db_, state = session_->state(), dir = options_.out_dir, outlines]() -> BackgroundTask::Completion {
            render::OutlinedPainter outlined(render::cpu_painter());
            session::export_all(*db, state, dir, "studio-design",
                                outlines ? static_cast<render::ShadedPainter&>(outlined) : render::cpu_painter());
            return [this, dir] { status_ = "exported " + (dir / "studio-design").string() + ".{glb,gltf,obj,png}"; };
        });
}

void StudioSession::save() {
    const std::filesystem::path path = options_.out_dir / "studio-session.json";
    background_.start("saving", [this, path, text = session_->to_json_text()]() -> BackgroundTask::Completion {
        io::write_file_atomically(path, text);
        return [this, path] { status_ = "saved " + path.string(); };
    });
}

void StudioSession::open_saved() { open_session(options_.out_dir / "studio-session.json"); }

void StudioSession::restore_recovered() {
    if (recovered_) open_session(recovered_->path), recovered_.reset();
}

void StudioSession::replace_session(session::Session loaded, const std::filesystem::path& path) {
    worker_.reset();  // joins: nothing may use the old session's encoder while it goes
    *session_ = std::move(loaded);
    worker_ = std::make_unique<RetrievalWorker>(*session_);
    status_ = "opened " + path.string();
    changed();
}

// A saved session (the one this studio saves, or --session) is replayed into a fresh session;
// on failure the message says why and names the autosave to open instead. `now`: on this
// thread (at start-up, before the first frame).
void StudioSession::open_session(const std::filesystem::path& path, bool now) {
    if (now) {
        try {
            replace_session(session::Session::load(path, *index_, session_options()), path);
        } catch (const std::exception& e) {
            status_ = e.what();
        }
        return;
    }
    // The replay runs on the worker against the index of now; the database does not move on
    // while a job runs (poll waits for the background task).
    background_.start("opening " + path.filename().string(),
                      [this, path, index = index_.get(), options = session_options()]() -> BackgroundTask::Completion {
                          try {
                              auto loaded =
                                  std::make_shared<session::Session>(session::Session::load(path, *index, options));
                              return [this, loaded, path] { replace_session(std::move(*loaded), path); };
                          } catch (const std::exception& e) {
                              return [this, message = std::string(e.what())] { status_ = message; };
                          }
                      });
}

}  // namespace s2d::studio
