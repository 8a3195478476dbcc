#pragma once
// The one drawing -> words pipeline (paper, "Preprocessing" and "Part retrieval"): a part's
// suggestive-contour drawings from a set of views, a user's strokes or a line picture are
// normalised into the matching size, thinned, described by GALF and quantised into the
// vocabulary of the term they serve. The offline build, the sketch encoder, `s2d features`,
// `s2d query` and the evaluation all go through a Describer, so a drawing made online is
// described exactly as the build described the database's drawings, with the parameters the
// database stores.
#include <array>
#include <filesystem>
#include <memory>
#include <mutex>
#include <vector>

#include "engine/contours/contour_params.h"
#include "engine/contours/view_sphere.h"
#include "engine/features/feature_backend.h"
#include "engine/features/galf.h"
#include "engine/features/line_image.h"
#include "engine/features/normalize.h"
#include "engine/features/strokes.h"
#include "engine/geometry/mesh.h"
#include "engine/index/term_index.h"
#include "engine/index/vocabulary.h"
#include "engine/index/word_search.h"

namespace s2d::gpu {
class Context;
}
namespace s2d::index {
class WordAssignerGpu;
}

namespace s2d::features {

class GalfGpu;
class SkeletonGpu;

// Every parameter that decides what a drawing's words are. A database stores it whole.
struct DescribeParams {
    contours::ContourParams contours;                 // how a part is drawn (render size, lines, culling)
    NormalizeParams normalize;                        // the matching size, margin and centre window
    GalfParams galf;                                  // the Gabor bank and the descriptor layout
    int drawing_version = contours::kDrawingVersion;  // the contour rules the drawings follow

    bool operator==(const DescribeParams&) const = default;
};

// The words of one drawing (one per kept keypoint), in the vocabulary of its term.
using Words = std::vector<uint16_t>;

// A part's words: the view sphere's drawings (sketch term), and its category's common view in
// both orientations, whole (style term) and inside the centre window (detail term).
struct PartWords {
    std::vector<Words> sketch;    // one per view-sphere direction
    std::array<Words, 2> style;   // common view, both orientations
    std::array<Words, 2> detail;  // centre window of the same two drawings
    bool operator==(const PartWords&) const = default;
};

// A part's drawings, normalised (not yet thinned), in the order of PartWords.
struct PartDrawings {
    std::vector<LineImage> sphere;
    std::array<LineImage, 2> style, detail;
};

// The three vocabularies, indexed by index::Term.
using Vocabularies = std::array<index::Vocabulary, index::kTermCount>;

// Where the feature stages run. Without a context everything runs on the CPU. A Describer with
// a Vulkan stage must be used from one thread at a time (its GPU objects are stateful); on the
// CPU every method may be called from several threads at once.
struct DescribeBackends {
    gpu::Context* context = nullptr;
    FeatureBackendChoice choice;  // which stages run on `context`
    // With every stage on Vulkan, words() runs them as one fused pass (FeaturePassGpu); false
    // runs them one by one, every intermediate back on the host (s2d bench compares the two).
    bool fuse = true;
};

class Describer {
public:
    explicit Describer(const DescribeParams& params, const Vocabularies* vocabularies = nullptr,
                       DescribeBackends backends = {});
    ~Describer();
    Describer(const Describer&) = delete;
    Describer& operator=(const Describer&) = delete;

    const DescribeParams& params() const { return params_; }
    const GalfExtractor& galf() const { return galf_; }
    // The vocabularies words are assigned in (owned by the caller; may be set after training).
    void set_vocabularies(const Vocabularies* vocabularies);
    const index::Vocabulary& vocabulary(index::Term term) const;

    // Normalised drawings.
    std::vector<LineImage> draw(const geometry::Mesh& mesh, const std::vector<contours::ViewFrame>& views) const;
    LineImage normalize_picture(const LineImage& picture) const;  // any line picture, e.g. a contour render
    LineImage normalize_sketch(const Sketch& sketch) const;       // throws SketchError when empty
    // A user's drawing from a file: an s2d stroke file (.json), SVG stroke paths (.svg) or a
    // line picture (PNG); throws
    // naming the file when it cannot be read or holds no lines.
    LineImage normalize_file(const std::filesystem::path& path) const;
    LineImage detail_window(const LineImage& normalized) const;  // the centre window s_detail compares
    PartDrawings draw_part(const geometry::Mesh& mesh, const std::vector<contours::ViewFrame>& sphere,
                           glm::vec3 common_view) const;

    // Features and words of normalised drawings.
    LineImage thin(const LineImage& normalized) const;
    GalfFeatures features(const LineImage& normalized) const;  // thinned, then GALF
    // Many drawings at once, through the chosen backends (on the CPU, on every thread).
    std::vector<GalfFeatures> features(const std::vector<LineImage>& normalized) const;
    Words words(index::Term term, const LineImage& normalized) const;
    // Many drawings at once, through the chosen backends (the GPU stages batch them).
    std::vector<Words> words(index::Term term, const std::vector<LineImage>& normalized) const;
    PartWords describe_part(const PartDrawings& drawings) const;
    // Many parts' drawings at once: one batch per term through the chosen backends.
    std::vector<PartWords> describe_parts(const std::vector<PartDrawings>& drawings) const;
    // Whether any stage runs on the Vulkan device (then one thread at a time).
    bool uses_gpu() const;
    PartWords describe_part(const geometry::Mesh& mesh, const std::vector<contours::ViewFrame>& sphere,
                            glm::vec3 common_view) const {
        return describe_part(draw_part(mesh, sphere, common_view));
    }

private:
    struct GpuStages;
    SkeletonGpu& gpu_thin() const;  // the Vulkan stages, made on first use
    GalfGpu& gpu_gabor() const;
    index::WordAssignerGpu& gpu_assign(index::Term term) const;
    // The CPU's word search of a term, made on first use (from any thread) and remade when the
    // vocabulary it was made from has been replaced.
    std::shared_ptr<const index::WordSearch> word_search(index::Term term) const;

    DescribeParams params_;
    GalfExtractor galf_;
    const Vocabularies* vocabularies_;
    DescribeBackends backends_;
    std::unique_ptr<GpuStages> gpu_;  // each Vulkan stage made on its first use
    struct CpuSearch {
        const float* centroids = nullptr;  // what it was made from
        size_t size = 0;
        std::shared_ptr<const index::WordSearch> search;
    };
    mutable std::mutex search_mutex_;
    mutable std::array<CpuSearch, index::kTermCount> search_;
};

}  // namespace s2d::features
