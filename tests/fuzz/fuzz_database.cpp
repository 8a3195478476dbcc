#include "tests/fuzz/fuzz_database.h"

#include <cstdio>
#include <cstdlib>
#include <exception>

#include "engine/database/store.h"
#include "tests/support/small_views.h"

namespace s2d::fuzz {
namespace {

// Smaller still than the tests' views: 64 px drawings with 16 x 16 keypoints. Every step a
// session replays encodes a sketch, which at the tests' 128 px and 32 x 32 keypoints was most
// of an input's time; what is fuzzed is the reading and the steps, not the numbers.
database::Database fuzz_database() {
    database::ViewBuildParams views = testing::small_view_params(6, 64, 40, 20000, 5);
    views.describe.galf.grid = 16;
    return testing::small_generated_database(6, views);
}

database::Database built_or_cached() {
    const char* cache = std::getenv("S2D_FUZZ_DATABASE");
    if (cache == nullptr || *cache == '\0') return fuzz_database();
    try {
        if (std::filesystem::exists(cache)) return database::read_database(cache);
    } catch (const std::exception& e) {
        // A file that does not read is built again and replaced, never fuzzed against.
        std::fprintf(stderr, "fuzz: building the database again: %s\n", e.what());
    }
    database::Database db = fuzz_database();
    database::write_database(cache, db);
    return db;
}

}  // namespace

const retrieval::RetrievalIndex& fuzz_index() {
    static const database::Database db = built_or_cached();
    static const retrieval::RetrievalIndex index(db);
    return index;
}

}  // namespace s2d::fuzz
