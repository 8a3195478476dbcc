#pragma once
// The design session as the studio drives it, apart from drawing: the database (which may
// still be building, and is swapped in as class groups finish), the retrieval index, the
// session with its autosave, retrieval off the UI thread, and the file jobs (export, save,
// open) on the background task. Every user action arrives here as a session step; errors
// become the status line's message instead of exceptions.
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "engine/session/recovery.h"
#include "engine/session/session.h"
#include "ui/studio/background_task.h"
#include "ui/studio/database_updates.h"
#include "ui/studio/retrieval_worker.h"
#include "ui/studio/studio.h"

namespace s2d::studio {

class StudioSession {
public:
    // `changed` is called after every change of the session's state (a step, undo, a swap).
    StudioSession(const StudioOptions& options, std::function<void()> changed);
    ~StudioSession();
    // Keeps an earlier run's unsaved autosave aside and opens the database if it is usable;
    // the first steps already call `changed`.
    void start();

    bool open() const { return session_ != nullptr; }  // false until the first class group is usable
    const session::Session& session() const { return *session_; }
    const database::Database& db() const { return *db_; }
    database::GrowingDatabase& source() { return updates_.source(); }
    database::ObjectClass wanted_class() const { return wanted_class_; }
    const std::string& status() const { return status_; }
    std::string busy() const { return background_.busy() ? background_.what() : std::string(); }
    bool retrieving() const { return session_ && (session_->state().retrieval_pending || worker_->busy()); }
    const std::optional<session::RecoveredSession>& recovered() const { return recovered_; }
    std::filesystem::path autosave_path() const { return options_.out_dir / "studio-session.json.autosave"; }
    double retrieval_ms() const { return last_retrieval_ms_; }
    double assembly_ms() const { return last_assembly_ms_; }

    // Once a frame: finished file jobs, a grown database (never swapped while `drawing` a
    // stroke or while a job runs) and finished retrievals. True when new candidates came.
    bool poll(bool drawing);

    void pick_class(database::ObjectClass c);
    void apply(const nlohmann::json& step);
    void undo();
    void redo();
    // The gallery's entry i: a candidate chosen (in place of design part `replacing`, if
    // given) or a suggestion added.
    void choose_entry(size_t i, std::optional<size_t> replacing);
    void export_design(bool outlines);
    void save();
    void open_saved();
    void restore_recovered();
    // Called before the members go (the background jobs' results are reported, not lost).
    void finish();

private:
    session::SessionOptions session_options() const;
    void adopt(IndexedDatabase next);
    void open_session(const std::filesystem::path& path, bool now = false);
    void replace_session(session::Session loaded, const std::filesystem::path& path);
    void poll_database();
    void changed();  // asks for the retrieval the new state needs, then tells the studio

    const StudioOptions& options_;
    std::function<void()> changed_;
    DatabaseUpdates updates_;
    std::shared_ptr<const database::Database> db_;  // null until the first class group is usable
    std::unique_ptr<retrieval::RetrievalIndex> index_;
    database::ObjectClass wanted_class_ = database::ObjectClass::Chair;
    std::unique_ptr<session::Session> session_;  // after the index it uses: destroyed first
    std::unique_ptr<RetrievalWorker> worker_;
    BackgroundTask background_;  // destroyed before the session and the index its jobs may use
    std::string status_;
    std::optional<session::RecoveredSession> recovered_;  // an earlier run's unsaved session, until restored
    double last_retrieval_ms_ = 0.0, last_assembly_ms_ = 0.0;
};

}  // namespace s2d::studio
