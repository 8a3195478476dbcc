// The build used while it runs (database/part_queue, the build's schedule,
// database/progressive_build): the wanted class group is described first, each group's early
// database has exactly the finished file's models and words for that group and nothing for the
// others, retrieval on it offers only finished parts, a session made on it replays on the
// finished file, a stopped build resumes to the same file, and the file appears only complete.
#include <atomic>
#include <set>

#include <gtest/gtest.h>

#include "database/build.h"
#include "database/part_queue.h"
#include "database/progressive_build.h"
#include "engine/evaluation/early_database.h"
#include "engine/io/stopped.h"
#include "engine/retrieval/retrieval.h"
#include "engine/session/script.h"
#include "engine/session/session.h"
#include "tests/support/small_views.h"
#include "tests/support/test_meshes.h"

namespace s2d {
namespace {

using database::ObjectClass;

TEST(PartQueue, TakesTheWantedGroupFirstAndOtherwiseTheCollectionOrder) {
    // Items 0-2 group 0, 3-4 group 1, 5 group 2.
    std::atomic<int> wanted = 1;
    database::PartQueue q({0, 0, 0, 1, 1, 2}, [&] { return wanted.load(); }, {});
    EXPECT_EQ(q.next(), 3u);
    EXPECT_EQ(q.finish(3), -1);
    wanted = 2;  // a preference that changes mid-way takes effect at the next item
    EXPECT_EQ(q.next(), 5u);
    EXPECT_EQ(q.finish(5), 2);  // its group's last item
    EXPECT_EQ(q.next(), 0u);    // group 2 is done: collection order
    wanted = 7;                 // no such group: collection order
    EXPECT_EQ(q.next(), 1u);
    EXPECT_EQ(q.next(), 2u);
    EXPECT_EQ(q.next(), 4u);
    EXPECT_FALSE(q.next().has_value());
    EXPECT_EQ(q.finish(0), -1);
    EXPECT_EQ(q.finish(4), 1);
    EXPECT_EQ(q.finish(2), -1);
    EXPECT_EQ(q.finish(1), 0);
    std::stop_source stop;
    database::PartQueue stopped({0, 0}, {}, stop.get_token());
    EXPECT_EQ(stopped.next(), 0u);
    stop.request_stop();
    EXPECT_FALSE(stopped.next().has_value());
}

database::BuildRequest small_request(const std::filesystem::path& out) {
    database::BuildRequest r;
    database::GeneratorParams g;
    g.count = 14;
    r.sources.push_back({.generator = g});
    r.views = testing::small_view_params(3, 96, 12, 3000, 3);
    r.out = out;
    return r;
}

std::filesystem::path fresh(const std::string& name) {
    std::filesystem::path p = testing::scratch_dir() / name;
    std::filesystem::remove_all(p);
    std::filesystem::remove_all(database::resume_folder(p));
    return p;
}

struct EarlyDatabase {
    int group;
    std::shared_ptr<const database::Database> db;
};

TEST(ProgressiveBuild, EachGroupIsUsableEarlyWithTheFinishedFilesWords) {
    const int lamps = database::class_group(ObjectClass::Lamp);
    database::BuildRequest request = small_request(fresh("early.s2db"));
    std::vector<EarlyDatabase> early;
    request.schedule.wanted_group = [&] { return lamps; };
    request.schedule.group_ready = [&](int group, std::shared_ptr<const database::Database> so_far) {
        early.push_back({group, so_far});
    };
    database::Database finished = database::build(request);
    ASSERT_TRUE(std::filesystem::exists(request.out));

    ASSERT_EQ(early.size(), 4u);  // chairs+tables, airplanes+birds, vases, lamps
    EXPECT_EQ(early[0].group, lamps) << "the wanted group comes first";
    std::set<int> finished_groups;
    for (const EarlyDatabase& e : early) {
        finished_groups.insert(e.group);
        ASSERT_EQ(e.db->models.size(), finished.models.size());
        EXPECT_EQ(database::encode_models(e.db->models), database::encode_models(finished.models));
        ASSERT_TRUE(e.db->views.has_value());
        for (int t = 0; t < index::kTermCount; ++t)
            EXPECT_EQ(e.db->views->vocabularies[size_t(t)].centroids,
                      finished.views->vocabularies[size_t(t)].centroids);
        for (size_t m = 0; m < finished.models.size(); ++m)
            for (size_t p = 0; p < finished.models[m].parts.size(); ++p) {
                bool done = finished_groups.count(database::class_group(finished.models[m].object_class)) > 0;
                EXPECT_EQ(database::has_words(*e.db->views, m, p), done) << finished.models[m].name;
                if (done) {
                    EXPECT_EQ(e.db->views->words[m][p], finished.views->words[m][p]) << finished.models[m].name;
                }
            }
    }
    // The evaluation's early database (made from the finished file) is what the build handed over.
    database::Database from_file = evaluation::early_database(finished, early[0].group);
    EXPECT_EQ(database::encode_view_data(*from_file.views), database::encode_view_data(*early[0].db->views));
    // Only a finished database goes to a file.
    std::string e =
        testing::error_of([&] { database::write_database(testing::scratch_dir() / "never.s2db", *early[0].db); });
    EXPECT_NE(e.find("has no words yet"), std::string::npos) << e;
    EXPECT_FALSE(std::filesystem::exists(testing::scratch_dir() / "never.s2db"));
}

TEST(ProgressiveBuild, RetrievalOnAnEarlyDatabaseOffersFinishedPartsAndItsSessionReplaysOnTheFile) {
    const int vases = database::class_group(ObjectClass::Vase);
    database::BuildRequest request = small_request(fresh("early-session.s2db"));
    std::shared_ptr<const database::Database> first;
    request.schedule.wanted_group = [&] { return vases; };
    request.schedule.group_ready = [&](int, std::shared_ptr<const database::Database> so_far) {
        if (!first) first = so_far;
    };
    database::Database finished = database::build(request);
    ASSERT_TRUE(first);
    retrieval::RetrievalIndex early(*first);
    size_t described = 0;
    for (uint32_t id = 0; id < early.part_count(); ++id) {
        const database::Model& m = first->models[early.part(id).model];
        EXPECT_EQ(early.described(id), m.object_class == ObjectClass::Vase) << m.name;
        described += early.described(id);
    }
    EXPECT_GT(described, 0u);

    // A vase designed on the early database, and the same steps on the finished file.
    nlohmann::json steps = {{{"op", "class"}, {"class", "vase"}}, {{"op", "label"}, {"label", "body"}},
                            {{"op", "trace"}, {"label", "body"}}, {{"op", "choose"}, {"rank", 0}},
                            {{"op", "label"}, {"label", "neck"}}, {{"op", "trace"}, {"label", "neck"}},
                            {{"op", "choose"}, {"rank", 0}}};
    session::Session s(early);
    session::ScriptOptions quiet;
    quiet.step_pictures = false;
    session::run_script(s, steps, {}, quiet);
    ASSERT_EQ(s.state().design.parts.empty(), false);
    for (const assembly::PlacedPart& p : s.state().design.parts)
        EXPECT_EQ(first->models[p.source.model].object_class, ObjectClass::Vase);
    std::filesystem::path saved = testing::scratch_dir() / "early-session.json";
    s.save(saved);
    retrieval::RetrievalIndex full(finished);
    session::Session again = session::Session::load(saved, full);
    ASSERT_EQ(again.state().design.parts.size(), s.state().design.parts.size());
    for (size_t i = 0; i < s.state().design.parts.size(); ++i)
        EXPECT_EQ(again.state().design.parts[i].source, s.state().design.parts[i].source);  // the chosen parts are kept
}

TEST(ProgressiveBuild, AStoppedBuildWritesNoFileAndResumesToTheSameFile) {
    std::filesystem::path out = fresh("stopped.s2db");
    database::BuildRequest reference_request = small_request(fresh("unstopped.s2db"));
    database::Database reference = database::build(reference_request);

    database::BuildRequest request = small_request(out);
    std::stop_source stop;
    std::atomic<size_t> finished_parts = 0;
    request.schedule.stop = stop.get_token();
    request.schedule.part_finished = [&](size_t) {
        if (++finished_parts == 5) stop.request_stop();
    };
    EXPECT_THROW(database::build(request), Stopped);
    EXPECT_FALSE(std::filesystem::exists(out));
    EXPECT_TRUE(std::filesystem::exists(database::resume_folder(out)));

    database::BuildRequest again = small_request(out);
    database::BuildReport report;
    database::Database resumed = database::build(again, {}, &report);
    EXPECT_GE(report.views.parts_reused, 5u);
    EXPECT_EQ(report.views.vocabularies_trained, 0);
    EXPECT_EQ(database::encode_view_data(*resumed.views), database::encode_view_data(*reference.views));
    EXPECT_FALSE(std::filesystem::exists(database::resume_folder(out)));
}

TEST(ProgressiveBuild, WaitsForTheAskedClassThenCompletesOnItsOwnThread) {
    std::filesystem::path out = fresh("threaded.s2db");
    database::ProgressiveBuild build(small_request(out), ObjectClass::Lamp);
    std::shared_ptr<const database::Database> lamps = build.wait_for(ObjectClass::Lamp);
    ASSERT_TRUE(lamps);
    for (size_t m = 0; m < lamps->models.size(); ++m)
        if (lamps->models[m].object_class == ObjectClass::Lamp) {
            EXPECT_TRUE(database::has_words(*lamps->views, m, 0));
        }
    EXPECT_TRUE(build.ready_for(ObjectClass::Lamp));
    std::shared_ptr<const database::Database> all = build.wait_complete();
    EXPECT_TRUE(build.status().complete);
    EXPECT_TRUE(std::filesystem::exists(out));
    for (ObjectClass c : database::kAllClasses) EXPECT_EQ(build.ready_for(c), all);
    database::BuildStatus status = build.status();
    for (const auto& [c, p] : status.classes) EXPECT_EQ(p.described, p.parts) << database::class_name(c);
    EXPECT_EQ(status.classes.size(), 6u);
}

TEST(ProgressiveBuild, ItsDestructorStopsTheBuildAndTheNextOneResumes) {
    std::filesystem::path out = fresh("destroyed.s2db");
    {
        database::ProgressiveBuild build(small_request(out), ObjectClass::Vase);
        build.wait_for(ObjectClass::Vase);
    }  // stopped here, or finished if it was quicker than the stop
    database::ProgressiveBuild again(small_request(out), ObjectClass::Vase);
    EXPECT_TRUE(again.wait_for(ObjectClass::Vase));
    again.wait_complete();
    EXPECT_TRUE(std::filesystem::exists(out));
}

}  // namespace
}  // namespace s2d
