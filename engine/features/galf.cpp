#include "engine/features/galf.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <mutex>
#include <numbers>
#include <stdexcept>

#include <fftw3.h>

namespace s2d::features {
namespace {
// FFTW's planner is not thread-safe; execution with the new-array interface is.
std::mutex& planner_mutex() {
    static std::mutex m;
    return m;
}
// A pixel coordinate of the image on the response grid (response pixel k covers image pixels
// [k*step, (k+1)*step), sampled at k*step).
int on_response_grid(float x, int step) { return int(std::lround(x / float(step))); }

GalfGeometry make_geometry(int n, const GalfParams& params) {
    GalfGeometry g;
    const float patch = params.feature_size * float(n);
    const float cell = patch / float(params.cells);
    for (int k = 0; k < params.grid; ++k) {
        const float c = keypoint_coordinate(k, params.grid, n);
        g.patch_lo.push_back(int(std::lround(c - 0.5f * patch)));
        g.patch_hi.push_back(int(std::lround(c + 0.5f * patch)));
        for (int i = 0; i < params.cells; ++i) {
            g.cell_lo.push_back(on_response_grid(c - 0.5f * patch + float(i) * cell, params.response_step));
            g.cell_hi.push_back(on_response_grid(c - 0.5f * patch + float(i + 1) * cell, params.response_step));
        }
    }
    return g;
}

}  // namespace

struct GalfExtractor::Plans {
    fftwf_plan forward = nullptr;  // size^2 real to half complex
    fftwf_plan inverse = nullptr;  // response_size^2 complex to complex
    ~Plans() {
        std::lock_guard lock(planner_mutex());
        if (forward) fftwf_destroy_plan(forward);
        if (inverse) fftwf_destroy_plan(inverse);
    }
};

GalfExtractor::GalfExtractor(int image_size, const GalfParams& params) : size_(image_size), params_(params) {
    if (image_size < 16 || image_size > 4096) throw std::invalid_argument("GALF image size must be within 16..4096");
    if (params.orientations < 1 || params.grid < 1 || params.cells < 1 || !(params.feature_size > 0.0f))
        throw std::invalid_argument("GALF parameters must be positive");
    if (params.response_step < 1 || image_size % params.response_step != 0)
        throw std::invalid_argument("GALF response step must divide the image size");
    geometry_ = make_geometry(image_size, params);
    const int n = size_;
    const int m = response_size();
    const float f0 = params.peak_frequency;
    const float s_par = params.bandwidth_ratio * f0;
    const float s_perp = params.line_width;
    for (int o = 0; o < params.orientations; ++o) {
        float theta = std::numbers::pi_v<float> * float(o) / float(params.orientations);
        float c = std::cos(theta), s = std::sin(theta);
        std::vector<float> g(size_t(m) * m);
        for (int ky = 0; ky < m; ++ky)
            for (int kx = 0; kx < m; ++kx) {
                // Frequency index in the full transform of this response-grid index.
                float fx = float(kx < m / 2 ? kx : kx - m) / float(n);
                float fy = float(ky < m / 2 ? ky : ky - m) / float(n);
                float par = fx * c + fy * s;
                float perp = -fx * s + fy * c;
                float e = (par - f0) * (par - f0) / (2.0f * s_par * s_par) + perp * perp / (2.0f * s_perp * s_perp);
                g[size_t(ky) * m + kx] = std::exp(-e);
            }
        filters_.push_back(std::move(g));
    }
    plans_ = std::make_unique<Plans>();
    std::lock_guard lock(planner_mutex());
    // FFTW_ESTIMATE, not FFTW_MEASURE: a measured plan is chosen by timing, so two processes
    // (or two machines of a cluster) could pick different algorithms, whose different rounding
    // moved a few features across word boundaries and, through k-means, every vocabulary: the
    // same collection built twice gave different databases (tests/cli/reproducible_build
    // failed 2 runs of 3 with measured plans). Estimated plans are the same on every run, at
    // the price of a somewhat slower transform (s2d bench's gabor row measures it).
    float* r = fftwf_alloc_real(size_t(n) * n);
    fftwf_complex* a = fftwf_alloc_complex(size_t(n) * (n / 2 + 1));
    fftwf_complex* b = fftwf_alloc_complex(size_t(m) * m);
    fftwf_complex* c = fftwf_alloc_complex(size_t(m) * m);
    plans_->forward = fftwf_plan_dft_r2c_2d(n, n, r, a, FFTW_ESTIMATE);
    plans_->inverse = fftwf_plan_dft_2d(m, m, b, c, FFTW_BACKWARD, FFTW_ESTIMATE);
    fftwf_free(r);
    fftwf_free(a);
    fftwf_free(b);
    fftwf_free(c);
    if (!plans_->forward || !plans_->inverse)
        throw std::runtime_error("FFTW could not plan a " + std::to_string(n) + "^2 transform");
}

GalfExtractor::~GalfExtractor() = default;

std::vector<std::vector<float>> GalfExtractor::responses(const LineImage& image) const {
    if (image.width != size_ || image.height != size_)
        throw std::invalid_argument("GALF expects " + std::to_string(size_) + "x" + std::to_string(size_) + " images");
    const int n = size_, m = response_size(), half = n / 2 + 1;
    const size_t n2 = size_t(n) * n, m2 = size_t(m) * m;
    // FFTW's arrays, kept per thread and size (FFTW-aligned like the arrays the plans were made
    // on): a build computes 200,000 responses, each of which allocated ~1 MB before.
    struct Buffers {
        size_t n2 = 0, m2 = 0;
        float* in = nullptr;
        fftwf_complex *spectrum = nullptr, *cropped = nullptr, *filtered = nullptr, *out = nullptr;
        void release() {
            fftwf_free(in);
            fftwf_free(spectrum);
            fftwf_free(cropped);
            fftwf_free(filtered);
            fftwf_free(out);
        }
        ~Buffers() { release(); }
    };
    thread_local Buffers buffers;
    if (buffers.n2 != n2 || buffers.m2 != m2) {
        buffers.release();
        buffers.n2 = n2;
        buffers.m2 = m2;
        buffers.in = fftwf_alloc_real(n2);
        buffers.spectrum = fftwf_alloc_complex(size_t(n) * half);
        buffers.cropped = fftwf_alloc_complex(m2);
        buffers.filtered = fftwf_alloc_complex(m2);
        buffers.out = fftwf_alloc_complex(m2);
    }
    float* in = buffers.in;
    fftwf_complex* spectrum = buffers.spectrum;
    fftwf_complex* cropped = buffers.cropped;
    fftwf_complex* filtered = buffers.filtered;
    fftwf_complex* out = buffers.out;
    for (size_t i = 0; i < n2; ++i) in[i] = image.pixels[i] ? 1.0f : 0.0f;
    fftwf_execute_dft_r2c(plans_->forward, in, spectrum);
    // The central m x m frequencies, negative ones wrapped as in a size-m transform; the half
    // spectrum of a real image gives the other half as complex conjugates.
    for (int ky = 0; ky < m; ++ky)
        for (int kx = 0; kx < m; ++kx) {
            int fx = kx < m / 2 ? kx : kx - m, fy = ky < m / 2 ? ky : ky - m;
            float re, im;
            if (fx >= 0) {
                const fftwf_complex& v = spectrum[size_t((fy + n) % n) * half + size_t(fx)];
                re = v[0];
                im = v[1];
            } else {
                const fftwf_complex& v = spectrum[size_t((n - fy) % n) * half + size_t(-fx)];
                re = v[0];
                im = -v[1];
            }
            cropped[size_t(ky) * m + kx][0] = re;
            cropped[size_t(ky) * m + kx][1] = im;
        }
    std::vector<std::vector<float>> maps;
    const float inv_n2 = 1.0f / float(n2);
    for (const std::vector<float>& g : filters_) {
        for (size_t i = 0; i < m2; ++i) {
            filtered[i][0] = cropped[i][0] * g[i];
            filtered[i][1] = cropped[i][1] * g[i];
        }
        fftwf_execute_dft(plans_->inverse, filtered, out);
        std::vector<float> map(m2);
        for (size_t i = 0; i < m2; ++i) map[i] = std::sqrt(out[i][0] * out[i][0] + out[i][1] * out[i][1]) * inv_n2;
        maps.push_back(std::move(map));
    }
    return maps;
}

GalfFeatures GalfExtractor::describe(const LineImage& image, const std::vector<std::vector<float>>& maps) const {
    const int n = size_, m = response_size();
    // Summed-area tables (one row and column of zeros in front) of a side x side grid.
    auto integral = [](int side, auto value) {
        const int stride = side + 1;
        std::vector<double> t(size_t(stride) * stride, 0.0);
        for (int y = 0; y < side; ++y) {
            double row = 0.0;
            for (int x = 0; x < side; ++x) {
                row += value(size_t(y) * side + x);
                t[size_t(y + 1) * stride + x + 1] = t[size_t(y) * stride + x + 1] + row;
            }
        }
        return t;
    };
    std::vector<std::vector<double>> tables;
    for (const auto& map : maps) tables.push_back(integral(m, [&](size_t i) { return double(map[i]); }));
    std::vector<double> lines = integral(n, [&](size_t i) { return image.pixels[i] ? 1.0 : 0.0; });
    auto box_sum = [](const std::vector<double>& t, int side, int x0, int y0, int x1, int y1) {
        const int stride = side + 1;
        x0 = std::clamp(x0, 0, side);
        x1 = std::clamp(x1, 0, side);
        y0 = std::clamp(y0, 0, side);
        y1 = std::clamp(y1, 0, side);
        if (x1 <= x0 || y1 <= y0) return 0.0;
        return t[size_t(y1) * stride + x1] - t[size_t(y0) * stride + x1] - t[size_t(y1) * stride + x0] +
               t[size_t(y0) * stride + x0];
    };
    const GalfGeometry& g = geometry_;
    const int cells = params_.cells;

    GalfFeatures f;
    f.dims = params_.dims();
    std::vector<float> d(size_t(f.dims));
    for (int gy = 0; gy < params_.grid; ++gy)
        for (int gx = 0; gx < params_.grid; ++gx) {
            if (box_sum(lines, n, g.patch_lo[size_t(gx)], g.patch_lo[size_t(gy)], g.patch_hi[size_t(gx)],
                        g.patch_hi[size_t(gy)]) == 0.0) {
                ++f.empty_patches;
                continue;
            }
            double norm2 = 0.0;
            size_t k = 0;
            for (int j = 0; j < cells; ++j)
                for (int i = 0; i < cells; ++i) {
                    const size_t cx = size_t(gx * cells + i), cy = size_t(gy * cells + j);
                    int x0 = g.cell_lo[cx], x1 = g.cell_hi[cx], y0 = g.cell_lo[cy], y1 = g.cell_hi[cy];
                    // Mean over the whole cell area: pixels outside the image count as zero.
                    double area = double(std::max(1, (x1 - x0) * (y1 - y0)));
                    for (const auto& t : tables) {
                        double mean = box_sum(t, m, x0, y0, x1, y1) / area;
                        d[k++] = float(mean);
                        norm2 += mean * mean;
                    }
                }
            if (norm2 <= 0.0) {
                ++f.empty_patches;
                continue;
            }
            float inv = float(1.0 / std::sqrt(norm2));
            for (float v : d) f.values.push_back(v * inv);
            f.keypoints.push_back(uint32_t(gy * params_.grid + gx));
        }
    return f;
}

}  // namespace s2d::features
