#include "tests/fuzz/fuzz_database.h"

#include <cstdio>
#include <cstdlib>
#include <exception>

#include "engine/database/store.h"
#include "tests/support/small_views.h"

namespace s2d::fuzz {
namespace {

database::Database built_or_cached() {
    const char* cache = std::getenv("S2D_FUZZ_DATABASE");
    if (cache == nullptr || *cache == '\0') return testing::small_generated_database(6);
    try {
        if (std::filesystem::exists(cache)) return database::read_database(cache);
    } catch (const std::exception& e) {
        // A file that does not read is built again and replaced, never fuzzed against.
        std::fprintf(stderr, "fuzz: building the database again: %s\n", e.what());
    }
    database::Database db = testing::small_generated_database(6);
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
