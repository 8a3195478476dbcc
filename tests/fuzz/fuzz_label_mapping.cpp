// Label-mapping files.
#include "tests/fuzz/fuzz_input.h"
#include "database/label_mapping.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const auto file = s2d::fuzz::write_input(data, size, ".json");
    s2d::fuzz::expect_read_or_refusal(file, [&] { s2d::database::read_label_mapping(file); });
    return 0;
}
