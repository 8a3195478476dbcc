#include "engine/features/describe.h"

#include <stdexcept>

#include "engine/contours/contour_cpu.h"
#include "engine/contours/contour_mesh.h"
#include "engine/features/galf_gpu.h"
#include "engine/features/line_picture.h"
#include "engine/features/skeleton.h"
#include "engine/features/skeleton_gpu.h"
#include "engine/index/assign_gpu.h"

namespace s2d::features {

// The Vulkan stages, made when first needed: one per stage, and one assigner per vocabulary.
struct Describer::GpuStages {
    std::unique_ptr<SkeletonGpu> thin;
    std::unique_ptr<GalfGpu> gabor;
    std::array<std::unique_ptr<index::WordAssignerGpu>, index::kTermCount> assign;
};

Describer::Describer(const DescribeParams& params, const Vocabularies* vocabularies, DescribeBackends backends)
    : params_(params), galf_(params.normalize.size, params.galf), vocabularies_(vocabularies), backends_(backends),
      gpu_(std::make_unique<GpuStages>()) {
    if (!backends_.context) backends_.choice = {};
}

Describer::~Describer() = default;

void Describer::set_vocabularies(const Vocabularies* vocabularies) {
    vocabularies_ = vocabularies;
    for (auto& a : gpu_->assign) a.reset();  // they hold copies of the old words
}

const index::Vocabulary& Describer::vocabulary(index::Term term) const {
    if (!vocabularies_) throw std::logic_error("Describer: words asked for before the vocabularies were given");
    return (*vocabularies_)[size_t(term)];
}

std::vector<LineImage> Describer::draw(const geometry::Mesh& mesh, const std::vector<contours::ViewFrame>& views) const {
    contours::LineImages li = contours::render_contours_cpu(contours::prepare_contour_mesh(mesh), views, params_.contours);
    std::vector<LineImage> out;
    out.reserve(views.size());
    for (int v = 0; v < li.views; ++v) out.push_back(normalize_picture(LineImage(li.size, li.size, li.view(v))));
    return out;
}

LineImage Describer::normalize_picture(const LineImage& picture) const { return normalize_image(picture, params_.normalize); }

LineImage Describer::normalize_sketch(const Sketch& sketch) const { return features::normalize_sketch(sketch, params_.normalize); }

LineImage Describer::normalize_file(const std::filesystem::path& path) const {
    if (path.extension() == ".json") {
        Sketch sketch = read_sketch(path);
        check_not_empty(sketch, path.string());
        return normalize_sketch(sketch);
    }
    return normalize_picture(read_line_picture(path));
}

LineImage Describer::detail_window(const LineImage& normalized) const { return centre_window_image(normalized, params_.normalize); }

PartDrawings Describer::draw_part(const geometry::Mesh& mesh, const std::vector<contours::ViewFrame>& sphere, glm::vec3 common_view) const {
    // One render of every view: the sphere's, then the common view both ways.
    std::vector<contours::ViewFrame> frames = sphere;
    frames.push_back(contours::view_frame(common_view));
    frames.push_back(contours::view_frame(-common_view));
    std::vector<LineImage> drawn = draw(mesh, frames);
    PartDrawings d;
    d.sphere.assign(std::make_move_iterator(drawn.begin()), std::make_move_iterator(drawn.begin() + std::ptrdiff_t(sphere.size())));
    for (size_t o = 0; o < 2; ++o) {
        d.style[o] = std::move(drawn[sphere.size() + o]);
        d.detail[o] = detail_window(d.style[o]);
    }
    return d;
}

LineImage Describer::thin(const LineImage& normalized) const { return skeletonize(normalized); }

GalfFeatures Describer::features(const LineImage& normalized) const { return galf_.extract(thin(normalized)); }

namespace {
Words narrow(const std::vector<uint32_t>& words) { return Words(words.begin(), words.end()); }
}  // namespace

Words Describer::words(index::Term term, const LineImage& normalized) const {
    if (backends_.context) return words(term, std::vector<LineImage>{normalized}).front();
    return narrow(index::assign_words(vocabulary(term), features(normalized).values));
}

std::vector<Words> Describer::words(index::Term term, const std::vector<LineImage>& normalized) const {
    const index::Vocabulary& vocab = vocabulary(term);
    const FeatureBackendChoice& c = backends_.choice;
    if (!backends_.context || !(c.thin.on_gpu || c.gabor.on_gpu || c.assign.on_gpu)) {
        std::vector<Words> out;
        out.reserve(normalized.size());
        for (const LineImage& im : normalized) out.push_back(narrow(index::assign_words(vocab, features(im).values)));
        return out;
    }
    gpu::Context& context = *backends_.context;
    std::vector<LineImage> thinned;
    if (c.thin.on_gpu) {
        if (!gpu_->thin) gpu_->thin = std::make_unique<SkeletonGpu>(context);
        thinned = gpu_->thin->skeletonize(normalized);
    } else {
        for (const LineImage& im : normalized) thinned.push_back(thin(im));
    }
    std::vector<GalfFeatures> described;
    if (c.gabor.on_gpu) {
        if (!gpu_->gabor) gpu_->gabor = std::make_unique<GalfGpu>(context, params_.normalize.size, params_.galf);
        described = gpu_->gabor->extract(thinned);
    } else {
        for (const LineImage& im : thinned) described.push_back(galf_.extract(im));
    }
    std::vector<Words> out;
    out.reserve(described.size());
    if (!c.assign.on_gpu) {
        for (const GalfFeatures& f : described) out.push_back(narrow(index::assign_words(vocab, f.values)));
        return out;
    }
    // Every drawing's features in one assignment: one submission for the whole batch.
    std::vector<float> all;
    for (const GalfFeatures& f : described) all.insert(all.end(), f.values.begin(), f.values.end());
    auto& assigner = gpu_->assign[size_t(term)];
    if (!assigner && !all.empty()) assigner = std::make_unique<index::WordAssignerGpu>(context, vocab);
    std::vector<uint32_t> words = all.empty() ? std::vector<uint32_t>{} : assigner->assign(all);
    size_t at = 0;
    for (const GalfFeatures& f : described) {
        const size_t n = size_t(f.count());
        out.push_back(Words(words.begin() + std::ptrdiff_t(at), words.begin() + std::ptrdiff_t(at + n)));
        at += n;
    }
    return out;
}

PartWords Describer::describe_part(const PartDrawings& d) const {
    PartWords w;
    w.sketch = words(index::Term::Sketch, d.sphere);
    for (size_t o = 0; o < 2; ++o) {
        w.style[o] = words(index::Term::Style, d.style[o]);
        w.detail[o] = words(index::Term::Detail, d.detail[o]);
    }
    return w;
}

}  // namespace s2d::features
