// Labeled PSB models: an OFF mesh and its labels file (the two parts of the input), imported
// as a model, which runs the part analysis on whatever geometry and labels the files hold.
#include "database/import_labeled_off.h"
#include "engine/geometry/mesh_io.h"
#include "tests/fuzz/fuzz_import.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::vector<std::string> parts = s2d::fuzz::split_parts(data, size);
    if (parts.size() != 2) return -1;  // not an input of this target: libFuzzer does not keep it
    const auto mesh =
        s2d::fuzz::write_input(reinterpret_cast<const uint8_t*>(parts[0].data()), parts[0].size(), ".off");
    const auto labels =
        s2d::fuzz::write_input(reinterpret_cast<const uint8_t*>(parts[1].data()), parts[1].size(), ".lab");
    size_t faces = 0;
    bool read = false;
    s2d::fuzz::expect_read_or_refusal(mesh, [&] {
        faces = s2d::geometry::read_off(mesh).faces.size();
        read = true;
    });
    if (!read) return 0;
    std::vector<std::string> face_labels;
    read = false;
    s2d::fuzz::expect_read_or_refusal(labels, [&] {
        face_labels = s2d::database::read_psb_labels(labels, faces);
        read = true;
    });
    if (!read) return 0;
    s2d::fuzz::expect_read_or_refusal(mesh, [&] {
        s2d::database::import_labeled_mesh(mesh, face_labels, s2d::database::ObjectClass::Chair, "Chair/1",
                                           s2d::fuzz::fuzz_import_options());
    });
    return 0;
}
