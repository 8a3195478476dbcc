// One describe pipeline: a database stores every drawing parameter, and a part's own drawing,
// described through the online path (the sketch encoder of the loaded file), gets exactly the
// words the build stored for it. Built with parameters that are not the defaults, so a
// parameter lost on the way to the file shows as different words.
#include <gtest/gtest.h>

#include "database/build.h"
#include "engine/contours/contour_cpu.h"
#include "engine/contours/contour_mesh.h"
#include "engine/io/section_file.h"
#include "engine/retrieval/sketch_encoder.h"
#include "tests/support/small_views.h"
#include "tests/support/test_meshes.h"

namespace s2d {
namespace {

database::ViewBuildParams unusual_params() {
    database::ViewBuildParams p = testing::small_view_params(3, 112, 20, 6000, 3);
    p.describe.contours.image_size = 160;
    p.describe.contours.line_width_px = 2.0f;
    p.describe.contours.sc_threshold = 0.02f;
    p.describe.normalize.margin = 0.08f;
    p.describe.galf.peak_frequency = 0.12f;
    p.describe.galf.line_width = 0.025f;
    p.describe.galf.feature_size = 0.12f;
    p.seed = 7;
    return p;
}

class Describe : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        database::BuildRequest request;
        request.sources.push_back({.generator = database::GeneratorParams{.count = 6}});
        request.views = unusual_params();
        request.out = testing::scratch_dir() / "describe.s2db";
        database::build(request);
        db_ = new database::Database(database::read_database(request.out));
    }
    static void TearDownTestSuite() { delete db_; }
    static database::Database* db_;
};
database::Database* Describe::db_ = nullptr;

TEST_F(Describe, EveryParameterComesBackFromTheFile) {
    ASSERT_TRUE(db_->views.has_value());
    EXPECT_TRUE(db_->views->params == unusual_params());
    EXPECT_FALSE(db_->views->params == database::ViewBuildParams{});
}

TEST_F(Describe, APartsOwnDrawingThroughTheOnlinePathGivesItsStoredWords) {
    retrieval::RetrievalIndex ix(*db_);
    retrieval::SketchEncoder encoder(ix);
    const features::DescribeParams& stored = db_->views->params.describe;
    contours::ViewSphere sphere(db_->views->params.views);
    features::Describer defaults(features::DescribeParams{}, &db_->views->vocabularies);
    size_t drawings = 0, differ_with_defaults = 0;
    for (size_t m = 0; m < db_->models.size(); ++m)
        for (size_t p = 0; p < db_->models[m].parts.size(); ++p) {
            // The drawing as a user's picture: a contour render, not yet normalised.
            contours::ContourMesh mesh = contours::prepare_contour_mesh(db_->models[m].parts[p].mesh);
            contours::LineImages li = contours::render_contours_cpu(mesh, sphere.frames(), stored.contours);
            for (int v = 0; v < li.views; ++v) {
                features::LineImage picture(li.size, li.size, li.view(v));
                features::Words online = encoder.words_of_picture(picture);
                EXPECT_EQ(online, db_->views->words[m][p].sketch[size_t(v)])
                    << db_->models[m].name << " part " << p << " view " << v;
                differ_with_defaults +=
                    defaults.words(index::Term::Sketch, defaults.normalize_picture(picture)) != online;
                ++drawings;
            }
        }
    EXPECT_GT(drawings, 40u);
    // The check can fail: described with the default parameters, the words are not the same.
    EXPECT_GT(differ_with_defaults, drawings / 2);
}

TEST(DatabaseFormat, AVersion2FileIsRefusedWithHowToRebuild) {
    io::SectionFile file;
    std::string meta = "{}";
    file.set("meta", std::vector<uint8_t>(meta.begin(), meta.end()));
    file.set("models", database::encode_models({}));
    std::filesystem::path path = testing::scratch_dir() / "old.s2db";
    const char magic[4] = {'S', '2', 'D', 'B'};
    file.write(path, magic, 2);
    try {
        database::read_database(path);
        FAIL() << "a version-2 file was read";
    } catch (const io::FileError& e) {
        std::string m = e.what();
        EXPECT_NE(m.find("old.s2db: format version 2 was written by an older s2d (this one reads " +
                         std::to_string(database::kDatabaseFormatVersion)),
                  std::string::npos)
            << m;
        EXPECT_NE(m.find("s2d build SOURCES --out"), std::string::npos) << m;
        EXPECT_NE(m.find("s2d default-database --rebuild"), std::string::npos) << m;
    }
}

}  // namespace
}  // namespace s2d
