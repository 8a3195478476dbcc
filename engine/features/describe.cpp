#include "engine/features/describe.h"

#include <stdexcept>

#include "engine/contours/contour_cpu.h"
#include "engine/contours/contour_mesh.h"
#include "engine/features/feature_pass_gpu.h"
#include "engine/features/galf_gpu.h"
#include "engine/features/line_picture.h"
#include "engine/features/skeleton.h"
#include "engine/features/skeleton_gpu.h"
#include "engine/features/svg_sketch.h"
#include "engine/index/assign_gpu.h"

namespace s2d::features {

// The Vulkan stages, made when first needed: one per stage, one assigner per vocabulary, and
// the fused pass through the first two and an assigner when every stage runs on Vulkan.
struct Describer::GpuStages {
    std::unique_ptr<SkeletonGpu> thin;
    std::unique_ptr<GalfGpu> gabor;
    std::array<std::unique_ptr<index::WordAssignerGpu>, index::kTermCount> assign;
    std::unique_ptr<FeaturePassGpu> fused;  // uses thin and gabor: destroyed before them
};

Describer::Describer(const DescribeParams& params, const Vocabularies* vocabularies, DescribeBackends backends)
    : params_(params),
      galf_(params.normalize.size, params.galf),
      vocabularies_(vocabularies),
      backends_(backends),
      gpu_(std::make_unique<GpuStages>()) {
    if (!backends_.context) backends_.choice = {};
}

Describer::~Describer() = default;

void Describer::set_vocabularies(const Vocabularies* vocabularies) {
    vocabularies_ = vocabularies;
    for (auto& a : gpu_->assign) a.reset();  // they hold copies of the old words
    std::lock_guard lock(search_mutex_);
    for (CpuSearch& s : search_) s = {};
}

std::shared_ptr<const index::WordSearch> Describer::word_search(index::Term term) const {
    const index::Vocabulary& v = vocabulary(term);
    std::lock_guard lock(search_mutex_);
    CpuSearch& s = search_[size_t(term)];
    if (!s.search || s.centroids != v.centroids.data() || s.size != v.centroids.size()) {
        s = {v.centroids.data(), v.centroids.size(), std::make_shared<const index::WordSearch>(v)};
    }
    return s.search;  // shared: a search in use outlives a set_vocabularies() on another thread
}

namespace {
Words nearest_words(const index::WordSearch& search, std::span<const float> features) {
    std::vector<uint32_t> words(features.size() / size_t(search.dims()));
    search.nearest(features, words);
    return Words(words.begin(), words.end());
}
}  // namespace

const index::Vocabulary& Describer::vocabulary(index::Term term) const {
    if (!vocabularies_) throw std::logic_error("Describer: words asked for before the vocabularies were given");
    return (*vocabularies_)[size_t(term)];
}

std::vector<LineImage> Describer::draw(const geometry::Mesh& mesh,
                                       const std::vector<contours::ViewFrame>& views) const {
    contours::LineImages li =
        contours::render_contours_cpu(contours::prepare_contour_mesh(mesh), views, params_.contours);
    std::vector<LineImage> out;
    out.reserve(views.size());
    for (int v = 0; v < li.views; ++v) out.push_back(normalize_picture(LineImage(li.size, li.size, li.view(v))));
    return out;
}

LineImage Describer::normalize_picture(const LineImage& picture) const {
    return normalize_image(picture, params_.normalize);
}

LineImage Describer::normalize_sketch(const Sketch& sketch) const {
    return features::normalize_sketch(sketch, params_.normalize);
}

LineImage Describer::normalize_file(const std::filesystem::path& path) const {
    if (path.extension() == ".json" || path.extension() == ".svg") {
        Sketch sketch = path.extension() == ".svg" ? read_svg_sketch(path) : read_sketch(path);
        check_not_empty(sketch, path.string());
        return normalize_sketch(sketch);
    }
    return normalize_picture(read_line_picture(path));
}

LineImage Describer::detail_window(const LineImage& normalized) const {
    return centre_window_image(normalized, params_.normalize);
}

PartDrawings Describer::draw_part(const geometry::Mesh& mesh, const std::vector<contours::ViewFrame>& sphere,
                                  glm::vec3 common_view) const {
    // One render of every view: the sphere's, then the common view both ways.
    std::vector<contours::ViewFrame> frames = sphere;
    frames.push_back(contours::view_frame(common_view));
    frames.push_back(contours::view_frame(-common_view));
    std::vector<LineImage> drawn = draw(mesh, frames);
    PartDrawings d;
    d.sphere.assign(std::make_move_iterator(drawn.begin()),
                    std::make_move_iterator(drawn.begin() + std::ptrdiff_t(sphere.size())));
    for (size_t o = 0; o < 2; ++o) {
        d.style[o] = std::move(drawn[sphere.size() + o]);
        d.detail[o] = detail_window(d.style[o]);
    }
    return d;
}

LineImage Describer::thin(const LineImage& normalized) const { return skeletonize(normalized); }

GalfFeatures Describer::features(const LineImage& normalized) const { return galf_.extract(thin(normalized)); }

Words Describer::words(index::Term term, const LineImage& normalized) const {
    if (backends_.context) return words(term, std::vector<LineImage>{normalized}).front();
    return nearest_words(*word_search(term), features(normalized).values);
}

bool Describer::uses_gpu() const {
    const FeatureBackendChoice& c = backends_.choice;
    return backends_.context && (c.thin.on_gpu || c.gabor.on_gpu || c.assign.on_gpu);
}

SkeletonGpu& Describer::gpu_thin() const {
    if (!gpu_->thin) gpu_->thin = std::make_unique<SkeletonGpu>(*backends_.context);
    return *gpu_->thin;
}

GalfGpu& Describer::gpu_gabor() const {
    if (!gpu_->gabor) gpu_->gabor = std::make_unique<GalfGpu>(*backends_.context, params_.normalize.size, params_.galf);
    return *gpu_->gabor;
}

index::WordAssignerGpu& Describer::gpu_assign(index::Term term) const {
    auto& assigner = gpu_->assign[size_t(term)];
    if (!assigner) assigner = std::make_unique<index::WordAssignerGpu>(*backends_.context, vocabulary(term));
    return *assigner;
}

std::vector<GalfFeatures> Describer::features(const std::vector<LineImage>& normalized) const {
    const FeatureBackendChoice& c = backends_.choice;
    const long long count = (long long)normalized.size();
    std::vector<LineImage> thinned(normalized.size());
    if (backends_.context && c.thin.on_gpu) {
        if (!normalized.empty()) thinned = gpu_thin().skeletonize(normalized);
    } else {
#pragma omp parallel for schedule(dynamic)
        for (long long i = 0; i < count; ++i) thinned[size_t(i)] = thin(normalized[size_t(i)]);
    }
    std::vector<GalfFeatures> described(normalized.size());
    if (backends_.context && c.gabor.on_gpu) {
        if (!thinned.empty()) described = gpu_gabor().extract(thinned);
    } else {
#pragma omp parallel for schedule(dynamic)
        for (long long i = 0; i < count; ++i) described[size_t(i)] = galf_.extract(thinned[size_t(i)]);
    }
    return described;
}

std::vector<Words> Describer::words(index::Term term, const std::vector<LineImage>& normalized) const {
    const FeatureBackendChoice& c = backends_.choice;
    if (backends_.fuse && backends_.context && c.thin.on_gpu && c.gabor.on_gpu && c.assign.on_gpu &&
        backends_.context->has_float64()) {
        // Every stage on Vulkan: one fused pass, the drawings' data never back on the host
        // (it sums descriptors in double; without shaderFloat64 the stages run one by one).
        if (normalized.empty()) return {};
        if (!gpu_->fused) gpu_->fused = std::make_unique<FeaturePassGpu>(*backends_.context, gpu_thin(), gpu_gabor());
        return gpu_->fused->run(normalized, gpu_assign(term)).words;
    }
    std::vector<GalfFeatures> described = features(normalized);
    std::vector<Words> out(described.size());
    if (!(backends_.context && backends_.choice.assign.on_gpu)) {
        const std::shared_ptr<const index::WordSearch> held = word_search(term);
        const index::WordSearch& search = *held;
#pragma omp parallel for schedule(dynamic)
        for (long long i = 0; i < (long long)described.size(); ++i)
            out[size_t(i)] = nearest_words(search, described[size_t(i)].values);
        return out;
    }
    // Every drawing's features in one assignment: one submission for the whole batch.
    std::vector<float> all;
    for (const GalfFeatures& f : described) all.insert(all.end(), f.values.begin(), f.values.end());
    std::vector<uint32_t> words = all.empty() ? std::vector<uint32_t>{} : gpu_assign(term).assign(all);
    size_t at = 0;
    for (size_t i = 0; i < described.size(); ++i) {
        const size_t n = described[i].count();
        out[i] = Words(words.begin() + std::ptrdiff_t(at), words.begin() + std::ptrdiff_t(at + n));
        at += n;
    }
    return out;
}

PartWords Describer::describe_part(const PartDrawings& d) const { return describe_parts({d}).front(); }

std::vector<PartWords> Describer::describe_parts(const std::vector<PartDrawings>& drawings) const {
    std::vector<LineImage> sphere, style, detail;
    for (const PartDrawings& d : drawings) {
        sphere.insert(sphere.end(), d.sphere.begin(), d.sphere.end());
        style.insert(style.end(), d.style.begin(), d.style.end());
        detail.insert(detail.end(), d.detail.begin(), d.detail.end());
    }
    std::vector<Words> sphere_words = words(index::Term::Sketch, sphere);
    std::vector<Words> style_words = words(index::Term::Style, style);
    std::vector<Words> detail_words = words(index::Term::Detail, detail);
    std::vector<PartWords> out(drawings.size());
    size_t at = 0;
    for (size_t p = 0; p < drawings.size(); ++p) {
        const size_t n = drawings[p].sphere.size();
        out[p].sketch.assign(std::make_move_iterator(sphere_words.begin() + std::ptrdiff_t(at)),
                             std::make_move_iterator(sphere_words.begin() + std::ptrdiff_t(at + n)));
        at += n;
        for (size_t o = 0; o < 2; ++o) {
            out[p].style[o] = std::move(style_words[2 * p + o]);
            out[p].detail[o] = std::move(detail_words[2 * p + o]);
        }
    }
    return out;
}

}  // namespace s2d::features
