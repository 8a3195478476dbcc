// Design scripts, read and run against a small database (fuzz_database.h): strokes, traces,
// undo and redo and every session step, without step pictures. Export steps are left out:
// they write (the glTF, OBJ and pictures, which the tests check) rather than read, and painting
// four views takes longer than the 1 s a fuzz input may take in this instrumented build. Reading must
// succeed or refuse naming the file; running may refuse a step (`s2d design` puts the script's
// name in front of that message), but never with a bare JSON type error or a crash.
#include <cstdio>
#include <cstdlib>

#include "engine/session/script.h"
#include "tests/fuzz/fuzz_database.h"
#include "tests/fuzz/fuzz_input.h"

// The database is built before the first input, so its build is not counted against that
// input's time limit.
extern "C" int LLVMFuzzerInitialize(int*, char***) {
    s2d::fuzz::fuzz_index();
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const auto& index = s2d::fuzz::fuzz_index();
    const auto file = s2d::fuzz::write_input(data, size, ".json");
    nlohmann::json steps;
    bool read = false;
    s2d::fuzz::expect_read_or_refusal(file, [&] {
        steps = s2d::session::read_script(file);
        read = true;
    });
    if (!read) return 0;
    nlohmann::json kept = nlohmann::json::array();
    for (const nlohmann::json& step : steps)
        if (!(step.is_object() && step.contains("op") && step["op"] == "export")) kept.push_back(step);
    s2d::session::Session session(index);
    s2d::session::ScriptOptions options;
    options.out_dir = s2d::fuzz::scratch_folder() / "out";
    std::filesystem::create_directories(options.out_dir);
    options.step_pictures = false;
    try {
        s2d::session::run_script(session, kept, s2d::fuzz::scratch_folder(), options);
    } catch (const nlohmann::json::exception& e) {
        std::fprintf(stderr, "fuzz: a step refused with a bare JSON error: %s\n", e.what());
        std::abort();
    } catch (const std::exception&) {
        // A refused step, or a file a step names refused with that file's name.
    }
    return 0;
}
