// OBJ models: read, then imported as a model (its groups are the part labels), which
// runs the part analysis on whatever geometry the file holds.
#include "tests/fuzz/fuzz_import.h"
#include "tests/fuzz/fuzz_input.h"
#include "database/import_gltf.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const auto file = s2d::fuzz::write_input(data, size, ".obj");
    s2d::fuzz::expect_read_or_refusal(file, [&] {
        s2d::database::import_obj_model(file, s2d::database::ObjectClass::Chair, s2d::fuzz::fuzz_import_options());
    });
    return 0;
}
