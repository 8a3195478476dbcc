#pragma once
// The database the session and script targets replay against: 6 generated models with small
// views (tests/support/small_views.h; 64 px, 16 x 16 keypoints), built once per fuzzing
// process. Generation is seeded, so the seeds in corpus/fuzz_session/ carry this database's
// fingerprint.
//
// Building it takes 6 s in the instrumented tree (with the tests' 128 px views: 20 s on a quiet
// machine with two threads, about 75 s in CI's run),
// as long as a target's short run in CI, so scripts/fuzz.sh names a file in S2D_FUZZ_DATABASE: the first target that
// finds no readable database there builds it and writes it, the next one reads it. fuzz.sh removes the file before its
// targets run, so a database from older code is never read.
#include "engine/retrieval/retrieval.h"

namespace s2d::fuzz {

const retrieval::RetrievalIndex& fuzz_index();

}  // namespace s2d::fuzz
