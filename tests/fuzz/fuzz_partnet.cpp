// PartNet shape folders: meta.json, result.json and the objs they name (the parts of the input,
// in that order; the objs are objs/original-1.obj, original-2.obj, ...), read and imported as a
// model of the shape's class (a chair where model_cat is none of s2d's), which runs the
// hierarchy's labelling, the two-sided clean-up and the part analysis on whatever they hold.
#include <fstream>

#include "database/import_partnet.h"
#include "tests/fuzz/fuzz_import.h"
#include "tests/fuzz/fuzz_input.h"

namespace {

void write(const std::filesystem::path& path, const std::string& bytes) {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(bytes.data(), std::streamsize(bytes.size()));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::vector<std::string> parts = s2d::fuzz::split_parts(data, size);
    if (parts.size() < 2 || parts.size() > 10) return -1;  // not an input of this target
    const std::filesystem::path shape = s2d::fuzz::scratch_folder() / "partnet-shape";
    std::filesystem::remove_all(shape);
    std::filesystem::create_directories(shape / "objs");
    write(shape / "meta.json", parts[0]);
    write(shape / "result.json", parts[1]);
    for (size_t i = 2; i < parts.size(); ++i)
        write(shape / "objs" / ("original-" + std::to_string(i - 1) + ".obj"), parts[i]);
    s2d::fuzz::expect_read_or_refusal(shape, [&] {
        const s2d::database::PartNetShape read = s2d::database::read_partnet_shape(shape);
        s2d::database::ImportOptions options = s2d::fuzz::fuzz_import_options();
        options.mapping = s2d::database::partnet_mapping();
        const auto c = s2d::database::partnet_class(read.meta.category).value_or(s2d::database::ObjectClass::Chair);
        s2d::database::import_partnet_shape(read, c, options);
    });
    return 0;
}
