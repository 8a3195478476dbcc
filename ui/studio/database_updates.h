#pragma once
// The studio's database while the default one is still building (database::GrowingDatabase):
// when a newer database is usable (a class group has finished), its retrieval index is made
// and the session's steps are replayed on it on a thread of its own, so the canvas keeps
// drawing; the studio swaps both in between frames. Every database of one build holds the
// same models in the same order, so the steps replay exactly (their chosen parts are named).
#include <future>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "engine/database/growing_database.h"
#include "engine/retrieval/retrieval.h"
#include "engine/session/session.h"

namespace s2d::studio {

struct IndexedDatabase {
    std::shared_ptr<const database::Database> db;
    std::unique_ptr<retrieval::RetrievalIndex> index;  // over *db
    std::unique_ptr<session::Session> session;         // `steps` replayed on it; null when there was no session
    std::vector<nlohmann::json> steps;                 // what was replayed, to see whether the session moved on since
    size_t cursor = 0;
};

class DatabaseUpdates {
public:
    explicit DatabaseUpdates(database::GrowingDatabase& source) : source_(source) {}
    ~DatabaseUpdates();  // waits for work in flight

    database::GrowingDatabase& source() { return source_; }

    // The newest usable database: before there is one (`current` null), the one covering
    // `wanted`; then any newer one. When it is newer than `current`, starts making its index
    // (and replaying `session`'s steps with `options`) unless that is already under way.
    void check(const database::Database* current, database::ObjectClass wanted, const session::Session* session,
               const session::SessionOptions& options);
    // The finished work, once; throws what making it threw.
    std::optional<IndexedDatabase> take();

private:
    database::GrowingDatabase& source_;
    std::future<IndexedDatabase> work_;
};

}  // namespace s2d::studio
