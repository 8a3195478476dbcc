#pragma once
// GALF, the Gabor local line-based feature of Eitz et al. 2012, "Sketch-Based Shape Retrieval"
// (SIGGRAPH): a line image is filtered by `orientations` Gabor filters in the frequency domain;
// on a regular grid of keypoints, a square patch is split into cells x cells cells, and the
// mean response magnitude of each orientation in each cell forms the descriptor
// (4 x 4 x 4 = 64 values), L2-normalised. Patches without a line pixel are dropped.
//
// The filter of orientation theta, in frequencies (f_par, f_perp) in cycles per pixel along
// and across theta:  G = exp(-(f_par - f0)^2 / (2 s_par^2) - f_perp^2 / (2 s_perp^2)),
// with f0 = peak_frequency, s_par = bandwidth_ratio * f0 and s_perp = line_width; the
// response is the magnitude of the (complex) inverse transform of the filtered spectrum.
//
// The filtered spectrum is band-limited (it lies within f0 + 5 s_par of zero, where the filter
// is below 4e-6), so the response is computed on a coarser grid: every `response_step`-th
// pixel, by an inverse transform of only the central (size / step)^2 frequencies. The values
// are exactly those of the full-resolution response at those pixels, but for the filter's
// tails past the cut; the CPU and GPU paths both do this.
#include <cstdint>
#include <memory>
#include <vector>

#include "engine/features/line_image.h"

namespace s2d::features {

struct GalfParams {
    int orientations = 4;
    float peak_frequency = 0.1f;   // f0, cycles per pixel (Eitz's default)
    float line_width = 0.02f;      // s_perp, cycles per pixel (Eitz's default)
    float bandwidth_ratio = 0.3f;  // s_par / f0 (Eitz's default)
    float feature_size = 0.1f;     // patch side as a fraction of the image side (Eitz's default)
    int grid = 32;                 // grid x grid keypoints: the paper's 1024
    int cells = 4;                 // cells x cells cells per patch
    int response_step = 2;         // response grid spacing in pixels (1: full resolution)
    int dims() const { return cells * cells * orientations; }

    bool operator==(const GalfParams&) const = default;
};

struct GalfFeatures {
    int dims = 64;
    std::vector<float> values;        // count by dims
    std::vector<uint32_t> keypoints;  // count: keypoint index, row-major in the grid
    int empty_patches = 0;            // keypoints dropped for having no line pixel
    size_t count() const { return keypoints.size(); }
};

// Where each keypoint's patch and cells lie, the same for x and y (the grid is square): one
// table that the CPU describe() and the GPU descriptor kernel both read, so both cut the
// patches at the same pixels. Bounds are half-open and unclamped (a patch at the border
// reaches past the image; pixels outside count as zero).
struct GalfGeometry {
    std::vector<int> patch_lo, patch_hi;  // per grid index: the patch, in image pixels
    std::vector<int> cell_lo, cell_hi;    // per grid index * cells + cell: the cells, in response pixels
};

// Filters and FFT plans for one image size; extract() may be called from several threads.
class GalfExtractor {
public:
    GalfExtractor(int image_size, const GalfParams& params = {});
    ~GalfExtractor();
    GalfExtractor(const GalfExtractor&) = delete;
    GalfExtractor& operator=(const GalfExtractor&) = delete;

    // The `orientations` response maps of a size x size image, each response_size()^2 floats.
    std::vector<std::vector<float>> responses(const LineImage& image) const;
    int response_size() const { return size_ / params_.response_step; }
    // Descriptors from the response maps and the image's line pixels.
    GalfFeatures describe(const LineImage& image, const std::vector<std::vector<float>>& responses) const;
    GalfFeatures extract(const LineImage& image) const { return describe(image, responses(image)); }

    const GalfParams& params() const { return params_; }
    int image_size() const { return size_; }
    // The frequency-domain filter of one orientation on the response grid's frequencies:
    // response_size()^2 values in FFT order (index (ky, kx), negative frequencies wrapped).
    const std::vector<float>& filter(int orientation) const { return filters_[size_t(orientation)]; }
    const GalfGeometry& geometry() const { return geometry_; }

private:
    struct Plans;
    int size_;
    GalfParams params_;
    GalfGeometry geometry_;
    std::vector<std::vector<float>> filters_;
    std::unique_ptr<Plans> plans_;
};

// Keypoint centre of grid index k in an image of `size` pixels.
inline float keypoint_coordinate(int k, int grid, int size) { return (float(k) + 0.5f) * float(size) / float(grid); }

}  // namespace s2d::features
