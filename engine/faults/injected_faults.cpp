#include "engine/faults/injected_faults.h"

#include <atomic>
#include <cstdlib>

namespace s2d::faults {
namespace {

struct Armed {
    std::string point;
    std::string arg;
};

const std::optional<Armed>& armed() {
    static const std::optional<Armed> a = []() -> std::optional<Armed> {
        const char* v = std::getenv("S2D_INJECT_FAULT");
        if (!v || !*v) return std::nullopt;
        const std::string s = v;
        const size_t colon = s.find(':');
        if (colon == std::string::npos) return Armed{s, ""};
        return Armed{s.substr(0, colon), s.substr(colon + 1)};
    }();
    return a;
}

std::atomic<long> calls{0};

// 1-based count of this call at the armed point, or 0 when `point` is not the armed one.
long count_call(std::string_view point) {
    const auto& a = armed();
    if (!a || a->point != point) return 0;
    return ++calls;
}

long nth() {
    const std::string& arg = armed()->arg;
    const long n = arg.empty() ? 1 : std::atol(arg.c_str());
    return n < 1 ? 1 : n;
}

bool and_later() { return !armed()->arg.empty() && armed()->arg.back() == '+'; }

}  // namespace

std::optional<std::string> injected_fault(std::string_view point) {
    const auto& a = armed();
    if (!a || a->point != point) return std::nullopt;
    return a->arg;
}

bool fail_now(std::string_view point) {
    const long c = count_call(point);
    return c != 0 && (c == nth() || (and_later() && c > nth()));
}

}  // namespace s2d::faults
