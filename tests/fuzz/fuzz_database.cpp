#include "tests/fuzz/fuzz_database.h"

#include "tests/support/small_views.h"

namespace s2d::fuzz {

const retrieval::RetrievalIndex& fuzz_index() {
    static const database::Database db = testing::small_generated_database(6);
    static const retrieval::RetrievalIndex index(db);
    return index;
}

}  // namespace s2d::fuzz
