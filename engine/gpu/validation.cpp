#include "engine/gpu/validation.h"

#include <atomic>
#include <cstdio>
#include <utility>

namespace s2d::gpu {

namespace {
std::atomic<size_t> process_total{0};
}

size_t validation_messages_in_process() { return process_total.load(); }

void ValidationSink::add(ValidationMessage message) {
    ++process_total;
    std::lock_guard lock(mutex_);
    if (echo_)
        std::fprintf(stderr, "vulkan validation %s: %s\n", message.is_error ? "error" : "warning",
                     message.text.c_str());
    messages_.push_back(std::move(message));
}

std::vector<ValidationMessage> ValidationSink::take() {
    std::lock_guard lock(mutex_);
    return std::exchange(messages_, {});
}

size_t ValidationSink::count() const {
    std::lock_guard lock(mutex_);
    return messages_.size();
}

}  // namespace s2d::gpu
