// What a database's sections hold: the input is the raw "meta", "models" and (when there are
// more parts) "views" and a shard's "light_fields" sections, stored in a well-formed container (compressed,
// checksummed) and read back, so that every mutation reaches the decoders instead of the zstd frames.
#include "engine/database/store.h"
#include "engine/io/section_file.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::vector<std::string> parts = s2d::fuzz::split_parts(data, size);
    if (parts.size() < 2 || parts.size() > 4) return -1;  // not an input of this target
    static const char* const names[] = {"meta", "models", "views", "light_fields"};
    s2d::io::SectionFile sections;
    for (size_t i = 0; i < parts.size(); ++i)
        sections.set(names[i], std::vector<uint8_t>(parts[i].begin(), parts[i].end()));
    const auto file = s2d::fuzz::scratch_folder() / "input.s2db";
    sections.write(file, "S2DB", s2d::database::kDatabaseFormatVersion);
    s2d::fuzz::expect_read_or_refusal(file, [&] { s2d::database::read_database(file); });
    return 0;
}
