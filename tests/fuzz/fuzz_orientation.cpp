// Orientation-override files.
#include "tests/fuzz/fuzz_input.h"
#include "database/orientation.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const auto file = s2d::fuzz::write_input(data, size, ".json");
    s2d::fuzz::expect_read_or_refusal(file, [&] { s2d::database::read_orientation_overrides(file); });
    return 0;
}
