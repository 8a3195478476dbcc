// SVG sketches.
#include "tests/fuzz/fuzz_input.h"
#include "engine/features/svg_sketch.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const auto file = s2d::fuzz::write_input(data, size, ".svg");
    s2d::fuzz::expect_read_or_refusal(file, [&] { s2d::features::read_svg_sketch(file); });
    return 0;
}
