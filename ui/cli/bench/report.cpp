#include "ui/cli/bench/report.h"

#include <cmath>
#include <cstdio>

namespace s2d::cli::bench {
namespace {

// 4122.7 -> "4,123"; below 100, one decimal (81.4 -> "81.4").
std::string count(double v) {
    if (v <= 0.0) return "-";
    char buf[64];
    if (v < 100.0) {
        std::snprintf(buf, sizeof buf, "%.1f", v);
        return buf;
    }
    std::string digits = std::to_string((long long)std::llround(v)), out;
    for (size_t i = 0; i < digits.size(); ++i) {
        if (i > 0 && (digits.size() - i) % 3 == 0) out += ',';
        out += digits[i];
    }
    return out;
}

std::string fixed(double v, int decimals) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
    return buf;
}

double gflops(const StageResult& s, double per_s, double share = 1.0) {
    return s.flops_per_item * share * per_s * 1e-9;
}

// GFLOP/s and the share of the CPU's FMA peak, where the stage's operations are counted. The
// peak applies to the Vulkan path only on a CPU device.
std::string rate(const StageResult& s, double per_s, const BenchReport& r, bool peak_applies, double share = 1.0) {
    if (s.flops_per_item <= 0.0 || per_s <= 0.0) return "";
    std::string out = fixed(gflops(s, per_s, share), 1) + " GFLOP/s";
    if (peak_applies && r.cpu_peak.gflops > 0.0)
        out += " (" + fixed(100.0 * gflops(s, per_s, share) / r.cpu_peak.gflops, 1) + "% of peak)";
    return out;
}

}  // namespace

std::string format_table(const BenchReport& r) {
    const bool device_is_cpu = r.device_type == "cpu";
    std::string out;
    out += "Device: " + r.device + " (" + r.device_type + "); CPU: " + std::to_string(r.cpu_peak.threads) +
           " threads, FMA peak " + fixed(r.cpu_peak.gflops, 0) + " GFLOP/s" +
           (r.cpu_peak.avx2_fma ? "" : " (no AVX2+FMA: portable loop)") + "\n";
    out += "Input: " + r.input + (r.quick ? " (--quick)" : "") + "\n\n";
    out += "| stage | unit | CPU /s | Vulkan /s | Vulkan / CPU | CPU GFLOP/s | Vulkan GFLOP/s |\n";
    out += "|---|---|---|---|---|---|---|\n";
    for (const StageResult& s : r.stages) {
        out += "| " + s.name + " | " + s.unit + " | " + count(s.cpu_per_s) + " | " + count(s.vulkan_per_s) + " | " +
               (s.cpu_per_s > 0.0 && s.vulkan_per_s > 0.0 ? fixed(s.ratio(), s.ratio() < 0.1 ? 3 : 2) : "-") + " | " +
               rate(s, s.cpu_per_s, r, true, s.cpu_work_share) + " | " + rate(s, s.vulkan_per_s, r, device_is_cpu) +
               " |\n";
    }
    return out;
}

std::string format_summary(const BenchReport& r) {
    std::string out;
    for (const StageResult& s : r.stages) {
        out += "- " + s.name + ": CPU " + count(s.cpu_per_s) + " " + s.unit + "/s, Vulkan " + count(s.vulkan_per_s) +
               " " + s.unit + "/s";
        if (s.cpu_per_s > 0.0 && s.vulkan_per_s > 0.0) out += " (" + fixed(s.ratio(), 3) + "x)";
        out += " -- " + s.note + "\n";
    }
    return out;
}

nlohmann::json to_json(const BenchReport& r) {
    nlohmann::json j;
    j["device"] = r.device;
    j["device_type"] = r.device_type;
    j["quick"] = r.quick;
    j["input"] = r.input;
    j["cpu_peak"] = {{"gflops", r.cpu_peak.gflops}, {"threads", r.cpu_peak.threads}, {"avx2_fma", r.cpu_peak.avx2_fma}};
    j["stages"] = nlohmann::json::array();
    for (const StageResult& s : r.stages) {
        nlohmann::json st = {{"name", s.name},
                             {"unit", s.unit},
                             {"items", s.items},
                             {"cpu_per_s", s.cpu_per_s},
                             {"vulkan_per_s", s.vulkan_per_s},
                             {"ratio", s.ratio()},
                             {"note", s.note}};
        if (s.flops_per_item > 0.0) {
            st["flops_per_item"] = s.flops_per_item;
            st["cpu_work_share"] = s.cpu_work_share;
            st["cpu_gflops"] = gflops(s, s.cpu_per_s, s.cpu_work_share);
            st["vulkan_gflops"] = gflops(s, s.vulkan_per_s);
        }
        j["stages"].push_back(st);
    }
    return j;
}

}  // namespace s2d::cli::bench
