#pragma once
// What the gallery offers at one moment: the candidates for the sketch while there are any,
// otherwise the suggestions after a placement. The studio's thumbnails, its hover preview and
// the step pictures all take the list from here.
#include <optional>
#include <string>
#include <vector>

#include "engine/database/store.h"
#include "engine/session/session_state.h"

namespace s2d::session {

struct GalleryEntry {
    retrieval::PartRef ref;
    const database::Part* part = nullptr;
    std::optional<double> score;  // a candidate's retrieval score; none for a suggestion
};

struct Gallery {
    bool candidates = false;  // true: entries are candidates (choose); false: suggestions (add)
    std::vector<GalleryEntry> entries;
};

// At most `limit` entries, best first.
Gallery gallery_of(const database::Database& db, const SessionState& state, size_t limit);

// The caption under an entry's thumbnail: its 1-based number and score, or its label.
std::string gallery_caption(const Gallery& gallery, size_t i);

}  // namespace s2d::session
