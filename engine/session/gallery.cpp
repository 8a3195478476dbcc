#include "engine/session/gallery.h"

#include <cstdio>

namespace s2d::session {

Gallery gallery_of(const database::Database& db, const SessionState& state, size_t limit) {
    Gallery g;
    g.candidates = !state.candidates.empty();
    const size_t n = std::min(limit, g.candidates ? state.candidates.size() : state.suggestions.size());
    for (size_t i = 0; i < n; ++i) {
        GalleryEntry e;
        e.ref = g.candidates ? state.candidates[i].part : state.suggestions[i];
        e.part = &db.models[e.ref.model].parts[e.ref.part];
        if (g.candidates) e.score = state.candidates[i].score;
        g.entries.push_back(e);
    }
    return g;
}

std::string gallery_caption(const Gallery& gallery, size_t i) {
    const GalleryEntry& e = gallery.entries[i];
    char text[96];
    if (e.score)
        std::snprintf(text, sizeof text, "%zu  %.3f", i + 1, *e.score);
    else
        std::snprintf(text, sizeof text, "%zu  %s", i + 1, e.part->label.c_str());
    return text;
}

}  // namespace s2d::session
