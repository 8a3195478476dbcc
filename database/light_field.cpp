#include "database/light_field.h"

#include <cmath>
#include <complex>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "engine/render/shaded_cpu.h"

namespace s2d::database {
namespace {

// The 20 vertices of a regular dodecahedron, one of each antipodal pair (10 directions).
std::vector<glm::vec3> dodecahedron_directions() {
    const float phi = (1.0f + std::sqrt(5.0f)) / 2.0f, inv = 1.0f / phi;
    std::vector<glm::vec3> all;
    for (float x : {-1.0f, 1.0f})
        for (float y : {-1.0f, 1.0f})
            for (float z : {-1.0f, 1.0f}) all.push_back({x, y, z});
    for (float a : {-inv, inv})
        for (float b : {-phi, phi}) {
            all.push_back({0.0f, a, b});
            all.push_back({a, b, 0.0f});
            all.push_back({b, 0.0f, a});
        }
    std::vector<glm::vec3> half;
    for (glm::vec3 v : all) {
        glm::vec3 u = glm::normalize(v);
        bool seen = false;
        for (glm::vec3 h : half) seen |= glm::dot(h, u) < -0.999f;
        if (!seen) half.push_back(u);
    }
    return half;  // 10
}

double factorial(int n) { return n <= 1 ? 1.0 : n * factorial(n - 1); }

std::vector<float> describe_silhouette(const std::vector<uint8_t>& mask, int size) {
    // Centroid and extent: moments about the centroid, scaled by the farthest pixel.
    double cx = 0, cy = 0, count = 0;
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x)
            if (mask[size_t(y) * size + x]) {
                cx += x;
                cy += y;
                ++count;
            }
    std::vector<float> d;
    if (count == 0) return std::vector<float>(45, 0.0f);
    cx /= count;
    cy /= count;
    double rmax = 0.0;
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x)
            if (mask[size_t(y) * size + x]) rmax = std::max(rmax, std::hypot(x - cx, y - cy));
    rmax = std::max(rmax, 1.0);
    // Zernike moments: every (n, m) accumulated in one pass over the pixels, with the radial
    // polynomials' coefficients computed once and powers of rho and e^{-i theta} built up.
    struct Term {
        int n, m;
        std::vector<double> coefficient;  // of rho^(n - 2s), s = 0..(n-m)/2
    };
    static const std::vector<Term> terms = [] {
        std::vector<Term> t;
        for (int n = 1; n <= 10; ++n)
            for (int m = n % 2; m <= n; m += 2) {
                Term term{n, m, {}};
                for (int s = 0; s <= (n - m) / 2; ++s)
                    term.coefficient.push_back(
                        ((s % 2) ? -1.0 : 1.0) * factorial(n - s) /
                        (factorial(s) * factorial((n + m) / 2 - s) * factorial((n - m) / 2 - s)));
                t.push_back(std::move(term));
            }
        return t;
    }();
    std::vector<std::complex<double>> z(terms.size(), 0.0);
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            if (!mask[size_t(y) * size + x]) continue;
            double dx = (x - cx) / rmax, dy = (y - cy) / rmax, rho = std::hypot(dx, dy);
            if (rho > 1.0) continue;
            double pw[11];
            pw[0] = 1.0;
            for (int k = 1; k <= 10; ++k) pw[k] = pw[k - 1] * rho;
            std::complex<double> unit =
                rho > 0.0 ? std::complex<double>(dx / rho, -dy / rho) : std::complex<double>(1.0, 0.0);
            std::complex<double> turn[11];
            turn[0] = 1.0;
            for (int k = 1; k <= 10; ++k) turn[k] = turn[k - 1] * unit;
            for (size_t t = 0; t < terms.size(); ++t) {
                double r = 0.0;
                for (size_t s2 = 0; s2 < terms[t].coefficient.size(); ++s2)
                    r += terms[t].coefficient[s2] * pw[terms[t].n - 2 * int(s2)];
                z[t] += r * turn[terms[t].m];
            }
        }
    for (size_t t = 0; t < terms.size(); ++t)
        d.push_back(float(std::abs(z[t]) * (terms[t].n + 1) / (std::numbers::pi * count)));
    // Fourier descriptor of the silhouette's extent per direction from the centroid.
    const int rays = 64;
    std::vector<double> radius(rays, 0.0);
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x)
            if (mask[size_t(y) * size + x]) {
                double a = std::atan2(y - cy, x - cx);
                int k = int(std::floor((a + std::numbers::pi) / (2.0 * std::numbers::pi) * rays)) % rays;
                radius[size_t(k)] = std::max(radius[size_t(k)], std::hypot(x - cx, y - cy));
            }
    std::complex<double> dc = 0.0;
    for (double r : radius) dc += r;
    for (int k = 1; k <= 10; ++k) {
        std::complex<double> c = 0.0;
        for (int i = 0; i < rays; ++i) c += radius[size_t(i)] * std::polar(1.0, -2.0 * std::numbers::pi * k * i / rays);
        d.push_back(float(std::abs(c) / std::max(std::abs(dc), 1e-9)));
    }
    return d;  // 35 + 10
}

}  // namespace

LightField light_field(const Model& model, int image_size) {
    LightField lf;
    std::vector<render::ColoredMesh> parts;
    for (const Part& p : model.parts) parts.push_back({&p.mesh, glm::vec3(0.0f)});
    for (glm::vec3 dir : dodecahedron_directions()) {
        image::Image8 im = render::render_shaded(parts, contours::view_frame(dir), image_size);
        std::vector<uint8_t> mask(size_t(image_size) * image_size);
        for (size_t i = 0; i < mask.size(); ++i) mask[i] = im.pixels[3 * i] < 250 ? 1 : 0;
        lf.views.push_back(describe_silhouette(mask, image_size));
    }
    return lf;
}

float light_field_distance(const LightField& a, const LightField& b) {
    float s = 0.0f;
    for (size_t v = 0; v < a.views.size() && v < b.views.size(); ++v)
        for (size_t k = 0; k < a.views[v].size(); ++k) s += std::abs(a.views[v][k] - b.views[v][k]);
    return s;
}

std::map<ObjectClass, size_t> representatives(const std::vector<Model>& models, const std::vector<LightField>& fields) {
    // Each model's summed distance on its own thread (quadratic in a class's models: 10,000
    // models is tens of millions of distances), each sum in the same order as before; then the
    // least in model order, so the choice does not depend on the threads.
    std::vector<float> sums(models.size());
#pragma omp parallel for schedule(dynamic, 16)
    for (long long i = 0; i < (long long)models.size(); ++i) {
        float sum = 0.0f;
        for (size_t j = 0; j < models.size(); ++j)
            if (j != size_t(i) && models[j].object_class == models[size_t(i)].object_class)
                sum += light_field_distance(fields[size_t(i)], fields[j]);
        sums[size_t(i)] = sum;
    }
    std::map<ObjectClass, size_t> best;
    std::map<ObjectClass, float> best_sum;
    for (size_t i = 0; i < models.size(); ++i) {
        auto it = best_sum.find(models[i].object_class);
        if (it == best_sum.end() || sums[i] < it->second) {
            best_sum[models[i].object_class] = sums[i];
            best[models[i].object_class] = i;
        }
    }
    return best;
}

}  // namespace s2d::database

namespace s2d::database {

std::vector<LightField> light_fields(const std::vector<Model>& models) {
    std::vector<LightField> fields(models.size());
#pragma omp parallel for schedule(dynamic)
    for (int i = 0; i < int(models.size()); ++i) fields[size_t(i)] = light_field(models[size_t(i)]);
    return fields;
}

std::map<ObjectClass, std::string> class_representatives(const std::vector<Model>& models,
                                                         const std::vector<LightField>& fields) {
    std::map<ObjectClass, std::string> out;
    for (auto [c, index] : representatives(models, fields)) out[c] = models[index].name;
    return out;
}

std::map<ObjectClass, std::string> class_representatives(const std::vector<Model>& models) {
    return class_representatives(models, light_fields(models));
}

std::vector<float> flatten(const LightField& field) {
    std::vector<float> values;
    for (const std::vector<float>& v : field.views) values.insert(values.end(), v.begin(), v.end());
    return values;
}

LightField light_field_from(const std::vector<float>& values) {
    constexpr size_t kPerView = 45;  // 35 Zernike + 10 Fourier
    if (values.size() % kPerView)
        throw std::invalid_argument("a light field of " + std::to_string(values.size()) + " values (views of 45)");
    LightField f;
    for (size_t at = 0; at < values.size(); at += kPerView)
        f.views.emplace_back(values.begin() + std::ptrdiff_t(at), values.begin() + std::ptrdiff_t(at + kPerView));
    return f;
}

}  // namespace s2d::database
