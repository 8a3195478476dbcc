// The .s2db store: exact round trip, and each kind of damage refused with its own message.
#include <fstream>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include "database/import_labeled_off.h"
#include "database/sources.h"
#include "database/part_cutting.h"
#include "engine/database/store.h"
#include "engine/geometry/primitives.h"
#include "engine/io/atomic_file.h"
#include "engine/io/section_file.h"
#include "tests/support/test_meshes.h"
#include "tests/support/small_views.h"

namespace s2d {
namespace {

// A small two-part model made here: a seat (box) on a leg (cylinder) that touches it.
database::Database small_database() {
    geometry::Mesh seat = geometry::make_box({-0.5f, 0.0f, -0.5f}, {0.5f, 0.1f, 0.5f}, 3);
    geometry::Mesh leg = geometry::make_cylinder(0.05f, 0.6f, 12, 4, true);
    for (glm::vec3& p : leg.positions) p.y -= 0.3f;
    geometry::Mesh mesh = seat;
    geometry::append(mesh, leg);
    std::vector<std::string> labels(seat.faces.size(), "seat");
    labels.resize(mesh.faces.size(), "legs");
    database::normalize_into_frame(mesh, glm::mat3(1.0f));
    database::Database db;
    db.models.push_back(
        database::cut_into_parts(mesh, labels, database::ObjectClass::Chair, "test/stool", "made by the test"));
    db.meta.created_by = "test";
    db.meta.sources.push_back({"some/folder", "labeled-psb", 1, {{"note", "test"}}});
    db.meta.stage_seconds["import_and_analysis"] = 1.5;
    db.meta.representatives[database::ObjectClass::Chair] = "psb/Chair/101";
    db.meta.styles["psb/Chair/101"] = {{"family", 2}};
    return db;
}

std::filesystem::path temp(const std::string& name) { return testing::scratch_dir() / name; }

std::string error_reading(const std::filesystem::path& p) {
    try {
        database::read_database(p);
    } catch (const io::FileError& e) {
        return e.what();
    }
    return "";
}

TEST(Store, WriteThenReadGivesIdenticalContent) {
    database::Database db = small_database();
    ASSERT_EQ(db.models[0].parts.size(), 2u);
    ASSERT_EQ(db.models[0].contacts.size(), 1u);  // the leg touches the seat
    std::filesystem::path p = temp("small.s2db");
    database::write_database(p, db);
    database::Database back = database::read_database(p);
    EXPECT_EQ(database::encode_models(back.models), database::encode_models(db.models));
    EXPECT_EQ(back.meta, db.meta);
    // Writing what was read gives the same file, byte for byte.
    std::filesystem::path q = temp("small-again.s2db");
    database::write_database(q, back);
    EXPECT_EQ(io::read_file(p), io::read_file(q));
}

TEST(Store, RealModelsRoundTrip) {
    if (!testing::datasets_dir()) GTEST_SKIP() << "datasets not present";
    database::Database db;
    db.models =
        database::import_source(
            {.path = *testing::datasets_dir() / "labeled-psb", .categories = {"Chair", "Airplane"}, .limit = 2}, {}, {})
            .models;
    std::filesystem::path p = temp("psb.s2db");
    database::write_database(p, db);
    database::Database back = database::read_database(p);
    ASSERT_EQ(back.models.size(), 4u);
    EXPECT_EQ(database::encode_models(back.models), database::encode_models(db.models));
    EXPECT_EQ(back.models[0].parts[0].mesh.faces, db.models[0].parts[0].mesh.faces);
}

TEST(Store, DamageIsRefusedWithItsOwnMessage) {
    std::filesystem::path p = temp("damage.s2db");
    database::write_database(p, small_database());
    std::string good = io::read_file(p);
    auto with = [&](const std::string& bytes, const std::string& name) {
        std::filesystem::path q = temp(name);
        std::ofstream(q, std::ios::binary) << bytes;
        return error_reading(q);
    };
    std::string flipped = good;
    flipped[flipped.size() - 40] ^= 0x5a;  // inside the last section's payload
    EXPECT_NE(with(flipped, "flipped.s2db").find("is damaged (checksum mismatch)"), std::string::npos);
    EXPECT_NE(with(good.substr(0, good.size() - 100), "truncated.s2db").find("truncated: section"), std::string::npos);
    std::string future = good;
    future[4] = 42;
    EXPECT_NE(with(future, "future.s2db")
                  .find("format version 42 is newer than this s2d reads (" +
                        std::to_string(database::kDatabaseFormatVersion) + ")"),
              std::string::npos);
    // A well-formed file of an older format version (as an older s2d wrote it).
    io::SectionFile sections = io::SectionFile::read(p, "S2DB", database::kDatabaseFormatVersion);
    std::filesystem::path older = temp("older.s2db");
    sections.write(older, "S2DB", 1);
    EXPECT_NE(error_reading(older).find("format version 1 was written by an older s2d"), std::string::npos);
    // A flipped bit anywhere in the section table is caught (by the header checksum, or earlier
    // when the table no longer parses).
    for (size_t at = 8; at < 60; at += 7) {
        std::string header = good;
        header[at] ^= 1;
        std::string e = with(header, "header.s2db");
        EXPECT_NE(e.find("header.s2db"), std::string::npos) << "byte " << at << " flipped was accepted";
    }
    EXPECT_NE(with("hello world, not a database", "text.s2db").find("not an s2d S2DB file"), std::string::npos);
    EXPECT_NE(error_reading(temp("missing.s2db")).find("cannot open file"), std::string::npos);
}

TEST(Store, AnInterruptedWriteLeavesTheOldFileIntact) {
    std::filesystem::path p = temp("keep.s2db");
    database::Database db = small_database();
    database::write_database(p, db);
    std::string before = io::read_file(p);
    // The temporary file's name is taken by a folder, so the write fails before the rename,
    // as a crash mid-write would leave things: the old file must be untouched.
    std::filesystem::path blocker = p;
    blocker += ".tmp-" + std::to_string(::getpid());
    std::filesystem::create_directories(blocker);
    db.meta.created_by = "changed";
    EXPECT_THROW(database::write_database(p, db), io::FileError);
    std::filesystem::remove_all(blocker);
    EXPECT_EQ(io::read_file(p), before);
    EXPECT_EQ(database::read_database(p).meta.created_by, "test");
}

// What a kill between a write's start and its rename leaves: the next write of the same file
// removes a dead writer's temporary file and leaves a running writer's alone.
TEST(Store, TheNextWriteRemovesAKilledWritersTemporaryFile) {
    std::filesystem::path p = temp("tidy.s2db");
    const pid_t gone = ::fork();
    if (gone == 0) ::_exit(0);
    ASSERT_GT(gone, 0);
    int status = 0;
    ASSERT_EQ(::waitpid(gone, &status, 0), gone);
    auto temporary = [&](pid_t pid) {
        std::filesystem::path t = p;
        t += ".tmp-" + std::to_string(pid);
        io::write_file_atomically(t, std::string("half a database"));
        return t;
    };
    const std::filesystem::path dead = temporary(gone), running = temporary(::getppid());
    database::write_database(p, small_database());
    EXPECT_FALSE(std::filesystem::exists(dead)) << dead;
    EXPECT_TRUE(std::filesystem::exists(running)) << running;
    std::filesystem::remove(running);
    EXPECT_EQ(database::read_database(p).meta.created_by, "test");
}

}  // namespace
}  // namespace s2d

#include "database/default_database.h"
#include "database/view_build.h"

namespace s2d {
namespace {

TEST(ViewData, CommonViewsAndWordsRoundTripThroughTheStore) {
    database::GeneratorParams g;
    g.count = 6;  // one model of each class
    database::Database db = database::build_default_database(g);
    database::ViewBuildParams p = testing::small_view_params(3, 96, 16, 4000, 4);
    db.views = database::build_view_data(db.models, p);
    // A seat or table top is flat: its outline shows best from above, so its common view is
    // vertical; a chair back stands upright facing front, so its view is along z.
    EXPECT_GT(std::abs(db.views->common_view.at("seat").y), 0.95f);
    EXPECT_GT(std::abs(db.views->common_view.at("top").y), 0.95f);
    EXPECT_GT(std::abs(db.views->common_view.at("back").z), 0.9f);
    for (size_t m = 0; m < db.models.size(); ++m) {
        ASSERT_EQ(db.views->words[m].size(), db.models[m].parts.size());
        for (const database::PartWords& w : db.views->words[m]) {
            ASSERT_EQ(w.sketch.size(), 3u);
            size_t any = 0;
            for (const auto& v : w.sketch) any += v.size();
            EXPECT_GT(any, 0u) << db.models[m].name;  // every part draws something
            for (const auto& v : w.sketch)
                for (uint16_t word : v) EXPECT_LT(word, 16);
        }
    }
    std::filesystem::path path = temp("views.s2db");
    database::write_database(path, db);
    database::Database back = database::read_database(path);
    ASSERT_TRUE(back.views.has_value());
    EXPECT_EQ(database::encode_view_data(*back.views), database::encode_view_data(*db.views));
}

}  // namespace
}  // namespace s2d

namespace s2d {
namespace {

TEST(ViewData, AKilledBuildResumesWithoutRedoingFinishedWork) {
    database::GeneratorParams g;
    g.count = 6;
    database::Database db = database::build_default_database(g);
    database::ViewBuildParams p = testing::small_view_params(2, 96, 12, 3000, 3);
    std::filesystem::path work = temp("resume.partial");
    std::filesystem::remove_all(work);
    database::ViewBuildReport first;
    database::ViewData full = database::build_view_data(db.models, p, work, {}, &first);
    EXPECT_EQ(first.parts_reused, 0u);
    EXPECT_EQ(first.vocabularies_trained, 3);
    // As if killed part way: some parts' work is gone.
    size_t removed = 0;
    for (const auto& e : std::filesystem::directory_iterator(work))
        if (e.path().extension() == ".words" && removed < 5) {
            std::filesystem::remove(e.path());
            ++removed;
        }
    database::ViewBuildReport second;
    database::ViewData again = database::build_view_data(db.models, p, work, {}, &second);
    EXPECT_EQ(second.vocabularies_trained, 0);
    EXPECT_EQ(second.parts_described, removed);
    EXPECT_EQ(second.parts_reused, first.parts_described - removed);
    EXPECT_EQ(database::encode_view_data(again), database::encode_view_data(full));
    // Other parameters: the folder's contents are not reused.
    p.vocabulary_words = 10;
    database::ViewBuildReport third;
    database::build_view_data(db.models, p, work, {}, &third);
    EXPECT_EQ(third.parts_reused, 0u);
    EXPECT_EQ(third.vocabularies_trained, 3);
}

}  // namespace
}  // namespace s2d

namespace s2d {
namespace {

TEST(Store, AMetaFieldOfTheWrongTypeIsNamed) {
    nlohmann::json meta = {{"created_by", "s2d"}, {"stage_seconds", {{"views", "fast"}}}};
    std::string e = testing::error_of([&] { database::meta_from_json(meta, "x.s2db"); });
    EXPECT_NE(e.find("x.s2db, section meta, stage_seconds: wrong type"), std::string::npos) << e;
    e = testing::error_of([&] { database::meta_from_json({{"representatives", {{"sofa", "m"}}}}, "x.s2db"); });
    EXPECT_NE(e.find("x.s2db, section meta, representatives: 'sofa' is no class"), std::string::npos) << e;
    e = testing::error_of([&] { database::meta_from_json({{"sources", {{{"path", 3}}}}}, "x.s2db"); });
    EXPECT_NE(e.find("section meta, sources.path: wrong type"), std::string::npos) << e;
}

}  // namespace
}  // namespace s2d
