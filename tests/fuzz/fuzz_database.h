#pragma once
// The database the session and script targets replay against: 6 generated models with small
// views (tests/support/small_views.h), built once per fuzzing process. Generation is seeded,
// so the seeds in corpus/session/ carry this database's fingerprint.
#include "engine/retrieval/retrieval.h"

namespace s2d::fuzz {

const retrieval::RetrievalIndex& fuzz_index();

}  // namespace s2d::fuzz
