#include "ui/cli/bench/peak.h"

#include <chrono>
#include <cmath>
#include <immintrin.h>
#include <omp.h>

namespace s2d::cli::bench {
namespace {

// Ten independent chains of 8-lane FMAs hide the FMA latency (4 cycles, 2 ports) on AVX2
// cores; the result is returned so nothing is optimised away.
__attribute__((target("avx2,fma"))) float fma_chains_avx2(long iterations) {
    // Named registers, not an array: GCC keeps an array of __m256 in memory.
    __m256 a0 = _mm256_set1_ps(0.0f), a1 = _mm256_set1_ps(0.001f), a2 = _mm256_set1_ps(0.002f),
           a3 = _mm256_set1_ps(0.003f), a4 = _mm256_set1_ps(0.004f), a5 = _mm256_set1_ps(0.005f),
           a6 = _mm256_set1_ps(0.006f), a7 = _mm256_set1_ps(0.007f), a8 = _mm256_set1_ps(0.008f),
           a9 = _mm256_set1_ps(0.009f);
    const __m256 m = _mm256_set1_ps(0.9999f), c = _mm256_set1_ps(0.0001f);
    for (long k = 0; k < iterations; ++k) {
        a0 = _mm256_fmadd_ps(a0, m, c);
        a1 = _mm256_fmadd_ps(a1, m, c);
        a2 = _mm256_fmadd_ps(a2, m, c);
        a3 = _mm256_fmadd_ps(a3, m, c);
        a4 = _mm256_fmadd_ps(a4, m, c);
        a5 = _mm256_fmadd_ps(a5, m, c);
        a6 = _mm256_fmadd_ps(a6, m, c);
        a7 = _mm256_fmadd_ps(a7, m, c);
        a8 = _mm256_fmadd_ps(a8, m, c);
        a9 = _mm256_fmadd_ps(a9, m, c);
    }
    __m256 s = _mm256_add_ps(
        _mm256_add_ps(_mm256_add_ps(a0, a1), _mm256_add_ps(a2, a3)),
        _mm256_add_ps(_mm256_add_ps(_mm256_add_ps(a4, a5), _mm256_add_ps(a6, a7)), _mm256_add_ps(a8, a9)));
    float out[8];
    _mm256_storeu_ps(out, s);
    return out[0] + out[7];
}
constexpr double kFlopsPerIterationAvx2 = 10 * 8 * 2;

float fma_chains_portable(long iterations) {
    float a[8];
    for (int i = 0; i < 8; ++i) a[i] = 0.001f * float(i);
    for (long k = 0; k < iterations; ++k)
        for (float& v : a) v = std::fma(v, 0.9999f, 0.0001f);
    float s = 0.0f;
    for (float v : a) s += v;
    return s;
}
constexpr double kFlopsPerIterationPortable = 8 * 2;

}  // namespace

CpuPeak measure_cpu_peak(double seconds) {
    CpuPeak peak;
    peak.avx2_fma = __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
    peak.threads = omp_get_max_threads();
    const double per_iteration = peak.avx2_fma ? kFlopsPerIterationAvx2 : kFlopsPerIterationPortable;
    auto run = [&](long iterations) {
        volatile float sink = 0.0f;
        auto t0 = std::chrono::steady_clock::now();
#pragma omp parallel
        {
            float r = peak.avx2_fma ? fma_chains_avx2(iterations) : fma_chains_portable(iterations);
#pragma omp critical
            sink = sink + r;
        }
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    };
    long iterations = 1 << 20;
    double t = run(iterations);
    while (t < seconds / 4) {  // grow until one run is long enough to time
        iterations *= 2;
        t = run(iterations);
    }
    double best = t;
    for (int r = 0; r < 3; ++r) best = std::min(best, run(iterations));
    peak.gflops = double(iterations) * per_iteration * peak.threads / best * 1e-9;
    return peak;
}

}  // namespace s2d::cli::bench
