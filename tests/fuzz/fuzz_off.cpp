// OFF meshes (geometry::read_off).
#include "tests/fuzz/fuzz_input.h"
#include "engine/geometry/mesh_io.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const auto file = s2d::fuzz::write_input(data, size, ".off");
    s2d::fuzz::expect_read_or_refusal(file, [&] { s2d::geometry::read_off(file); });
    return 0;
}
