#pragma once
// The FMA peak of this machine's CPU, measured by a loop of independent fused multiply-adds on
// every thread: the ceiling both the CPU paths and a CPU Vulkan device (lavapipe) work under.
namespace s2d::cli::bench {

struct CpuPeak {
    double gflops = 0.0;  // all threads
    int threads = 0;
    bool avx2_fma = false;  // false: a portable loop, not the vector units' peak
};

CpuPeak measure_cpu_peak(double seconds);

}  // namespace s2d::cli::bench
