#include "engine/database/view_data.h"

#include "engine/io/atomic_file.h"

namespace s2d::database {

void write_view_params(io::ByteWriter& w, const ViewBuildParams& p) {
    w.u32(uint32_t(p.views));
    w.u32(uint32_t(p.vocabulary_words));
    w.u64(p.vocabulary_samples);
    w.u32(uint32_t(p.kmeans_iterations));
    w.u64(p.seed);
    const features::DescribeParams& d = p.describe;
    w.u32(uint32_t(d.drawing_version));
    const contours::ContourParams& c = d.contours;
    w.u32(uint32_t(c.image_size));
    w.f32(c.line_width_px);
    w.f32(c.sc_threshold);
    w.f32(c.sc_fade);
    w.f32(c.depth_offset);
    w.f32(c.margin);
    w.u32(uint32_t(c.silhouettes) | uint32_t(c.suggestive) << 1 | uint32_t(c.boundaries) << 2);
    w.u32(uint32_t(c.cull));
    // A retired field: the renderer's view batching, once stored as if it were a drawing
    // parameter. Written as every file has it (1), so earlier files' bytes and fingerprints stay.
    w.u32(1);
    const features::NormalizeParams& n = d.normalize;
    w.u32(uint32_t(n.size));
    w.f32(n.margin);
    w.f32(n.window_area);
    w.f32(n.stroke_width_px);
    const features::GalfParams& g = d.galf;
    w.u32(uint32_t(g.orientations));
    w.f32(g.peak_frequency);
    w.f32(g.line_width);
    w.f32(g.bandwidth_ratio);
    w.f32(g.feature_size);
    w.u32(uint32_t(g.grid));
    w.u32(uint32_t(g.cells));
    w.u32(uint32_t(g.response_step));
}

ViewBuildParams read_view_params(io::ByteReader& r) {
    ViewBuildParams p;
    auto positive = [&](uint32_t v, const char* field) {
        if (v == 0 || v > 1u << 20) r.fail(field, "out of range (" + std::to_string(v) + ")");
        return int(v);
    };
    p.views = int(r.u32("view count"));
    p.vocabulary_words = positive(r.u32("vocabulary size"), "vocabulary size");
    p.vocabulary_samples = r.u64("vocabulary samples");
    p.kmeans_iterations = int(r.u32("k-means iterations"));
    p.seed = r.u64("seed");
    features::DescribeParams& d = p.describe;
    d.drawing_version = int(r.u32("drawing version"));
    contours::ContourParams& c = d.contours;
    c.image_size = positive(r.u32("contour image size"), "contour image size");
    c.line_width_px = r.f32("contour line width");
    c.sc_threshold = r.f32("suggestive contour threshold");
    c.sc_fade = r.f32("suggestive contour fade");
    c.depth_offset = r.f32("contour depth offset");
    c.margin = r.f32("contour margin");
    uint32_t lines = r.u32("contour line kinds");
    c.silhouettes = lines & 1u;
    c.suggestive = lines & 2u;
    c.boundaries = lines & 4u;
    uint32_t cull = r.u32("contour culling");
    if (cull > uint32_t(contours::CullMode::None)) r.fail("contour culling", "unknown mode " + std::to_string(cull));
    c.cull = contours::CullMode(cull);
    r.u32("retired field (contour view batching)");  // read past: it never changed a drawing
    features::NormalizeParams& n = d.normalize;
    n.size = positive(r.u32("image size"), "image size");
    n.margin = r.f32("normalisation margin");
    n.window_area = r.f32("centre window area");
    n.stroke_width_px = r.f32("stroke width");
    features::GalfParams& g = d.galf;
    g.orientations = positive(r.u32("Gabor orientations"), "Gabor orientations");
    g.peak_frequency = r.f32("Gabor peak frequency");
    g.line_width = r.f32("Gabor line width");
    g.bandwidth_ratio = r.f32("Gabor bandwidth ratio");
    g.feature_size = r.f32("GALF feature size");
    g.grid = positive(r.u32("GALF grid"), "GALF grid");
    g.cells = positive(r.u32("GALF cells"), "GALF cells");
    g.response_step = positive(r.u32("Gabor response step"), "Gabor response step");
    return p;
}

uint64_t drawing_fingerprint(const std::vector<Model>& models, const ViewBuildParams& p) {
    io::ByteWriter w;
    write_view_params(w, p);
    for (const Model& m : models) {
        w.string(m.name);
        for (const Part& part : m.parts) {
            w.string(part.label);
            const geometry::Mesh& mesh = part.mesh;
            w.u64(io::checksum(
                {reinterpret_cast<const uint8_t*>(mesh.positions.data()), mesh.positions.size() * sizeof(glm::vec3)}));
            w.u64(io::checksum(
                {reinterpret_cast<const uint8_t*>(mesh.faces.data()), mesh.faces.size() * sizeof(glm::uvec3)}));
        }
    }
    return io::checksum(w.bytes());
}

bool has_words(const ViewData& data, size_t model, size_t part) {
    return model < data.words.size() && part < data.words[model].size() &&
           data.words[model][part].sketch.size() == size_t(data.params.views);
}

std::vector<uint8_t> encode_view_data(const ViewData& d) {
    io::ByteWriter w;
    write_view_params(w, d.params);
    w.u32(uint32_t(d.common_view.size()));
    for (const auto& [label, v] : d.common_view) {
        w.string(label);
        w.vec3(v);
    }
    for (const index::Vocabulary& v : d.vocabularies) {
        w.u32(uint32_t(v.dims));
        w.array(v.centroids);
    }
    w.u32(uint32_t(d.words.size()));
    for (const auto& model : d.words) {
        w.u32(uint32_t(model.size()));
        for (const PartWords& p : model) {
            w.u32(uint32_t(p.sketch.size()));
            for (const Words& v : p.sketch) w.array(v);
            for (const Words& v : p.style) w.array(v);
            for (const Words& v : p.detail) w.array(v);
        }
    }
    return w.bytes();
}

ViewData decode_view_data(const std::vector<uint8_t>& bytes, const std::string& origin) {
    io::ByteReader r(bytes, origin + ", section views");
    ViewData d;
    d.params = read_view_params(r);
    uint32_t labels = r.u32("common view count");
    for (uint32_t i = 0; i < labels; ++i) {
        std::string label = r.string("common view label");
        d.common_view[label] = r.vec3("common view");
    }
    for (index::Vocabulary& v : d.vocabularies) {
        v.dims = int(r.u32("vocabulary dims"));
        v.centroids = r.array<float>("vocabulary words");
        if (v.dims <= 0 || v.centroids.size() % size_t(v.dims))
            r.fail("vocabulary words", "not a whole number of words");
        if (v.dims != d.params.describe.galf.dims()) r.fail("vocabulary dims", "do not match the GALF parameters");
    }
    uint32_t models = r.u32("model count");
    for (uint32_t m = 0; m < models; ++m) {
        std::vector<PartWords>& model = d.words.emplace_back();
        uint32_t parts = r.u32("part count");
        for (uint32_t k = 0; k < parts; ++k) {
            PartWords& p = model.emplace_back();
            uint32_t views = r.u32("sketch view count");
            if (views != uint32_t(d.params.views)) r.fail("sketch view count", "does not match the view count");
            p.sketch.resize(views);
            // Words index the vocabularies: one past the end would be read out of bounds later.
            auto words = [&](index::Term term, const char* field) {
                Words w = r.array<uint16_t>(field);
                for (uint16_t x : w)
                    if (x >= d.vocabularies[size_t(term)].size())
                        r.fail(field, "word " + std::to_string(x) + " is not in the vocabulary");
                return w;
            };
            for (Words& v : p.sketch) v = words(index::Term::Sketch, "sketch words");
            for (Words& v : p.style) v = words(index::Term::Style, "style words");
            for (Words& v : p.detail) v = words(index::Term::Detail, "detail words");
        }
    }
    if (!r.at_end()) r.fail("end of section", "unexpected trailing bytes");
    return d;
}

}  // namespace s2d::database
