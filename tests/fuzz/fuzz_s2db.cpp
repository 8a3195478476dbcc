// Databases (.s2db) as raw files: the section container (header, table, zstd frames).
// Fuzz targets take a wrong checksum (io::checksums_refuse); fuzz_s2db_sections fuzzes what
// the sections hold.
#include "tests/fuzz/fuzz_input.h"
#include "engine/database/store.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const auto file = s2d::fuzz::write_input(data, size, ".s2db");
    s2d::fuzz::expect_read_or_refusal(file, [&] { s2d::database::read_database(file); });
    return 0;
}
