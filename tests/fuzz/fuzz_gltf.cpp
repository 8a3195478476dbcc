// glTF (JSON) models: read by tinygltf, then imported as a model.
#include "tests/fuzz/fuzz_import.h"
#include "tests/fuzz/fuzz_input.h"
#include "database/import_gltf.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const auto file = s2d::fuzz::write_input(data, size, ".gltf");
    s2d::fuzz::expect_read_or_refusal(file, [&] {
        s2d::database::import_gltf_model(file, std::nullopt, s2d::fuzz::fuzz_import_options(), nullptr,
                                         s2d::database::ObjectClass::Chair);
    });
    return 0;
}
