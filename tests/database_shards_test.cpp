// The sharded build (database/shards.h): a vocabulary set trained on a sample, shards built with
// it and merged equal the one-machine build with the same set (models, words, representatives,
// rankings); a re-run shard is the same file; and every shard merge cannot use is refused naming
// it.
#include <gtest/gtest.h>

#include "database/build.h"
#include "database/shards.h"
#include "engine/database/store.h"
#include "engine/index/vocabulary_file.h"
#include "engine/io/atomic_file.h"
#include "engine/io/section_file.h"
#include "engine/retrieval/retrieval.h"
#include "tests/support/small_views.h"
#include "tests/support/test_meshes.h"

namespace s2d {
namespace {

using testing::error_of;
namespace fs = std::filesystem;

// Fewer analysis samples than the default (6,000 and 1,500): the analysis is not what is tested,
// and the sanitizer builds run this fixture once per test case.
database::BuildRequest request_for(int count, size_t model_samples = 2000) {
    database::BuildRequest r;
    database::GeneratorParams g;
    g.count = count;
    r.sources.push_back({.generator = g});
    r.views = testing::small_view_params(6, 96, 24, 4000, 4);
    r.analysis.model_samples = model_samples;
    r.analysis.part_samples = 500;
    r.created_by = "s2d test";
    return r;
}

struct Sharded {
    fs::path dir;
    database::VocabularySet set;
    std::vector<fs::path> shards;
};

// The collection's vocabulary set (trained on `sample` of its models) and its N shards as files.
Sharded build_shards(const std::string& name, int count, uint32_t n, size_t sample) {
    Sharded s;
    s.dir = testing::fresh_scratch_dir(name);
    database::BuildRequest request = request_for(count);
    s.set = database::build_vocabulary_set(request, sample);
    database::write_vocabulary_set(s.dir / "V.s2dvs", s.set);
    for (uint32_t k = 0; k < n; ++k) {
        database::BuildRequest shard = request;
        shard.selection = {.shard = k, .shards = n};
        shard.vocabularies = &s.set;
        shard.out = s.dir / ("shard-" + std::to_string(k) + ".s2db");
        database::build(shard);
        s.shards.push_back(shard.out);
    }
    return s;
}

const Sharded& three_shards() {
    static const Sharded s = build_shards("sharded", 14, 3, 14);
    return s;
}

std::vector<uint8_t> views_bytes(const database::Database& db) { return database::encode_view_data(*db.views); }

TEST(Shards, TheMergeEqualsTheOneMachineBuildWithTheSameVocabularies) {
    const Sharded& s = three_shards();
    database::Database merged = database::merge_shards(s.shards, "s2d test");
    // Through a file, as s2d merge writes it.
    database::write_database(s.dir / "merged.s2db", merged);
    merged = database::read_database(s.dir / "merged.s2db");

    database::BuildRequest one = request_for(14);
    const database::VocabularySet set = database::read_vocabulary_set(s.dir / "V.s2dvs");
    one.vocabularies = &set;
    const database::Database whole = database::build_database(one);

    ASSERT_EQ(merged.models.size(), 14u);
    EXPECT_EQ(database::encode_models(merged.models), database::encode_models(whole.models));
    EXPECT_EQ(views_bytes(merged), views_bytes(whole));
    EXPECT_EQ(merged.meta.representatives, whole.meta.representatives);
    EXPECT_EQ(merged.meta.styles, whole.meta.styles);
    EXPECT_EQ(merged.meta.sources, whole.meta.sources);
    EXPECT_EQ(merged.meta.vocabularies, whole.meta.vocabularies);
    EXPECT_FALSE(merged.meta.shard);

    // The same rankings: every chair back's own drawing as the sketch, with and without a
    // placed part for context, from every view.
    retrieval::RetrievalIndex a(merged), b(whole);
    int queries = 0;
    for (uint32_t m = 0; m < whole.models.size(); ++m) {
        if (whole.models[m].object_class != database::ObjectClass::Chair) continue;
        for (uint32_t p = 0; p < whole.models[m].parts.size(); ++p) {
            if (whole.models[m].parts[p].label != "back") continue;
            for (int view = 0; view < b.views(); ++view) {
                retrieval::Query q;
                q.object_class = database::ObjectClass::Chair;
                q.label = "back";
                q.view = view;
                q.sketch = b.sketch(b.id_of({m, p}), view);
                q.top = 1000;
                if (view % 2) q.placed = {{m, p == 0 ? 1u : 0u}};
                std::vector<retrieval::Candidate> ra = retrieval::retrieve(a, q), rb = retrieval::retrieve(b, q);
                ASSERT_EQ(ra.size(), rb.size());
                for (size_t i = 0; i < ra.size(); ++i) {
                    EXPECT_EQ(ra[i].part, rb[i].part);
                    EXPECT_EQ(ra[i].score, rb[i].score);
                }
                ++queries;
            }
        }
    }
    EXPECT_GT(queries, 6);
}

// A job the scheduler runs again (after a failure, or twice) writes its shard again, atomically,
// with the same contents: only the stage times differ.
TEST(Shards, ARerunShardWritesTheSameShardAgain) {
    const Sharded& s = three_shards();
    const database::Database before = database::read_database(s.shards[1]);
    database::BuildRequest again = request_for(14);
    again.selection = {.shard = 1, .shards = 3};
    again.vocabularies = &s.set;
    again.out = s.shards[1];
    database::build(again);
    const database::Database after = database::read_database(s.shards[1]);
    EXPECT_EQ(database::encode_models(after.models), database::encode_models(before.models));
    EXPECT_EQ(views_bytes(after), views_bytes(before));
    EXPECT_EQ(after.meta.shard, before.meta.shard);
    EXPECT_FALSE(fs::exists(database::resume_folder(s.shards[1])));
}

TEST(Shards, MergeRefusesEveryShardItCannotUseNamingIt) {
    const Sharded& s = three_shards();
    auto merge = [&](std::vector<fs::path> files) {
        return error_of([&] { database::merge_shards(files, "s2d test"); });
    };

    std::string e = merge({s.shards[0], s.shards[2]});
    EXPECT_NE(e.find("shard 1 of 3 is missing"), std::string::npos) << e;
    e = merge({s.shards[0], s.shards[1], s.shards[1], s.shards[2]});
    EXPECT_NE(e.find("shard-1.s2db: shard 1 of 3 again"), std::string::npos) << e;
    fs::copy_file(s.shards[2], s.dir / "copy-of-2.s2db", fs::copy_options::overwrite_existing);
    e = merge({s.shards[0], s.shards[1], s.shards[2], s.dir / "copy-of-2.s2db"});
    EXPECT_NE(e.find("copy-of-2.s2db: shard 2 of 3 again (" + s.shards[2].string()), std::string::npos) << e;

    // A one-machine database is no shard.
    database::BuildRequest whole = request_for(14);
    whole.vocabularies = &s.set;
    whole.out = s.dir / "whole.s2db";
    database::build(whole);
    e = merge({s.shards[0], whole.out});
    EXPECT_NE(e.find("whole.s2db: not a shard"), std::string::npos) << e;

    // Shards of a split into 2, of other vocabularies, other parameters, another collection.
    auto shard_with = [&](database::BuildRequest r, uint32_t k, uint32_t n, const database::VocabularySet* set,
                          const std::string& file) {
        r.selection = {.shard = k, .shards = n};
        r.vocabularies = set;
        r.out = s.dir / file;
        database::build(r);
        return r.out;
    };
    e = merge({s.shards[0], shard_with(request_for(14), 1, 2, &s.set, "half.s2db")});
    EXPECT_NE(e.find("half.s2db: shard 1 of 2, but"), std::string::npos) << e;

    database::BuildRequest other_sample = request_for(14);
    other_sample.selection.seed = 9;  // another sample, other vocabularies, the same parameters
    const database::VocabularySet other = database::build_vocabulary_set(other_sample, 12);
    ASSERT_NE(database::vocabulary_set_id(other), database::vocabulary_set_id(s.set));
    e = merge({s.shards[0], shard_with(request_for(14), 1, 3, &other, "other-vocabularies.s2db"), s.shards[2]});
    EXPECT_NE(e.find("other-vocabularies.s2db: described with other vocabularies"), std::string::npos) << e;

    e = merge({s.shards[0], shard_with(request_for(14, 1500), 1, 3, &s.set, "other-analysis.s2db"), s.shards[2]});
    EXPECT_NE(e.find("other-analysis.s2db: built with other parameters"), std::string::npos) << e;

    e = merge({s.shards[0], shard_with(request_for(15), 1, 3, &s.set, "other-collection.s2db"), s.shards[2]});
    EXPECT_NE(e.find("other-collection.s2db: a shard of another collection"), std::string::npos) << e;
}

TEST(Shards, AShardNeedsItsVocabulariesAndASampleMustCoverEveryLabel) {
    database::BuildRequest r = request_for(14);
    r.selection = {.shard = 0, .shards = 2};
    EXPECT_NE(error_of([&] { database::build_database(r); }).find("a shard needs the vocabularies"), std::string::npos);
    // Two models of 14 cannot show every class's labels: the shard says which label is missing.
    const database::VocabularySet tiny = database::build_vocabulary_set(request_for(14), 2);
    r.vocabularies = &tiny;
    std::string e = error_of([&] { database::build_database(r); });
    EXPECT_NE(e.find("has no common view in the vocabulary set"), std::string::npos) << e;
    EXPECT_NE(e.find("--sample"), std::string::npos) << e;
}

TEST(Shards, AVocabularySetFileIsCheckedAndASingleVocabularyToldApart) {
    const Sharded& s = three_shards();
    const database::VocabularySet back = database::read_vocabulary_set(s.dir / "V.s2dvs");
    EXPECT_EQ(database::vocabulary_set_id(back), database::vocabulary_set_id(s.set));
    EXPECT_EQ(back.collection, s.set.collection);
    std::string bytes = io::read_file(s.dir / "V.s2dvs");
    bytes[bytes.size() - 5] ^= 0x20;
    io::write_file_atomically(s.dir / "damaged.s2dvs", bytes);
    std::string e = error_of([&] { database::read_vocabulary_set(s.dir / "damaged.s2dvs"); });
    EXPECT_NE(e.find("damaged.s2dvs"), std::string::npos) << e;
    // The reason, not the file's name again: a section's checksum (the flipped byte is near the end).
    EXPECT_NE(e.find("is damaged (checksum mismatch)"), std::string::npos) << e;
    // A meta section whose "format" is a number: refused naming the file, not nlohmann's error.
    io::SectionFile odd = io::SectionFile::read(s.dir / "V.s2dvs", "S2VS", database::kVocabularySetFormatVersion);
    const std::string meta = R"({"format": 3})";
    odd.set("meta", std::vector<uint8_t>(meta.begin(), meta.end()));
    odd.write(s.dir / "odd-meta.s2dvs", "S2VS", database::kVocabularySetFormatVersion);
    e = error_of([&] { database::read_vocabulary_set(s.dir / "odd-meta.s2dvs"); });
    EXPECT_NE(e.find("odd-meta.s2dvs: section meta is not a vocabulary set's"), std::string::npos) << e;
    index::write_vocabulary(s.dir / "single.s2dv", s.set.trained.vocabularies[0]);
    e = error_of([&] { database::read_vocabulary_set(s.dir / "single.s2dv"); });
    EXPECT_NE(e.find("single.s2dv: a single vocabulary"), std::string::npos) << e;
}

}  // namespace
}  // namespace s2d
