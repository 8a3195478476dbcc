// Vocabulary files (.s2dv). Fuzz targets take a wrong checksum (io::checksums_refuse).
#include "tests/fuzz/fuzz_input.h"
#include "engine/index/vocabulary_file.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const auto file = s2d::fuzz::write_input(data, size, ".s2dv");
    s2d::fuzz::expect_read_or_refusal(file, [&] { s2d::index::read_vocabulary(file); });
    return 0;
}
