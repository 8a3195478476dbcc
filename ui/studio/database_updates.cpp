#include "ui/studio/database_updates.h"

#include <chrono>

namespace s2d::studio {

DatabaseUpdates::~DatabaseUpdates() {
    if (work_.valid()) work_.wait();
}

void DatabaseUpdates::check(const database::Database* current, database::ObjectClass wanted,
                            const session::Session* session, const session::SessionOptions& options) {
    if (work_.valid()) return;
    std::shared_ptr<const database::Database> newest = source_.ready_for(wanted);
    for (database::ObjectClass c : database::kAllClasses)
        if (!newest && current) newest = source_.ready_for(c);
    if (!newest || newest.get() == current) return;
    std::vector<nlohmann::json> steps;
    size_t cursor = 0;
    if (session) steps = session->steps(), cursor = session->cursor();
    const bool replay = session != nullptr;
    work_ = std::async(std::launch::async, [newest, steps = std::move(steps), cursor, replay, options] {
        IndexedDatabase out;
        out.db = newest;
        out.index = std::make_unique<retrieval::RetrievalIndex>(*newest);
        if (replay)
            out.session =
                std::make_unique<session::Session>(session::Session::replay(*out.index, steps, cursor, options));
        out.steps = steps;
        out.cursor = cursor;
        return out;
    });
}

std::optional<IndexedDatabase> DatabaseUpdates::take() {
    if (!work_.valid() || work_.wait_for(std::chrono::seconds(0)) != std::future_status::ready) return std::nullopt;
    return work_.get();
}

}  // namespace s2d::studio
