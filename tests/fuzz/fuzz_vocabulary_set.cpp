// Vocabulary sets (s2d vocabularies, the S2VS file every shard of a sharded build reads). Fuzz
// targets take a wrong checksum (io::checksums_refuse), so mutations reach the decoders.
#include "database/vocabulary_set.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const auto file = s2d::fuzz::write_input(data, size, ".s2dvs");
    s2d::fuzz::expect_read_or_refusal(file, [&] { s2d::database::read_vocabulary_set(file); });
    return 0;
}
