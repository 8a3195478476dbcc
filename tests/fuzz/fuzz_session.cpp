// Session files, replayed step by step against a small database (fuzz_database.h). Fuzz
// targets take a wrong checksum (io::checksums_refuse), so mutated steps are replayed.
#include "engine/session/session.h"
#include "tests/fuzz/fuzz_database.h"
#include "tests/fuzz/fuzz_input.h"

// The database is built before the first input, so its build is not counted against that
// input's time limit.
extern "C" int LLVMFuzzerInitialize(int*, char***) {
    s2d::fuzz::fuzz_index();
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const auto& index = s2d::fuzz::fuzz_index();
    const auto file = s2d::fuzz::write_input(data, size, ".json");
    s2d::fuzz::expect_read_or_refusal(file, [&] { s2d::session::Session::load(file, index); });
    return 0;
}
