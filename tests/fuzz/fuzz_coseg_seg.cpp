// COSEG .seg label files, for a mesh of 12 faces, with and without a label map.
#include "tests/fuzz/fuzz_input.h"
#include "database/import_labeled_off.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const auto file = s2d::fuzz::write_input(data, size, ".seg");
    s2d::fuzz::expect_read_or_refusal(file, [&] { s2d::database::read_coseg_labels(file, 12, {}); });
    s2d::fuzz::expect_read_or_refusal(file, [&] {
        s2d::database::read_coseg_labels(file, 12, {{1, "back"}, {2, "seat"}, {3, "leg"}});
    });
    return 0;
}
