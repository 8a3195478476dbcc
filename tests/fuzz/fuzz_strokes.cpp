// Stroke files (s2d-strokes JSON).
#include "tests/fuzz/fuzz_input.h"
#include "engine/features/strokes.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const auto file = s2d::fuzz::write_input(data, size, ".json");
    s2d::fuzz::expect_read_or_refusal(file, [&] { s2d::features::read_sketch(file); });
    return 0;
}
