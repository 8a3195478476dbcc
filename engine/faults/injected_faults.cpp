#include "engine/faults/injected_faults.h"

#include <atomic>

namespace s2d::faults {
namespace {

struct Armed {
    std::string point;
    std::string arg;
};

std::optional<Armed>& armed() {
    static std::optional<Armed> a;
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

void arm_fault(std::string_view spec) {
    calls = 0;
    if (spec.empty()) {
        armed().reset();
        return;
    }
    const size_t colon = spec.find(':');
    if (colon == std::string_view::npos)
        armed() = Armed{std::string(spec), ""};
    else
        armed() = Armed{std::string(spec.substr(0, colon)), std::string(spec.substr(colon + 1))};
}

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
