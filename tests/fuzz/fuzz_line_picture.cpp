// Line pictures (PNG and whatever else stb_image reads).
#include "tests/fuzz/fuzz_input.h"
#include "engine/features/line_picture.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const auto file = s2d::fuzz::write_input(data, size, ".png");
    s2d::fuzz::expect_read_or_refusal(file, [&] { s2d::features::read_line_picture(file); });
    return 0;
}
