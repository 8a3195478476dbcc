#pragma once
// Collects the messages of the Khronos validation layer so that tests can fail on any of them.
#include <mutex>
#include <string>
#include <vector>

namespace s2d::gpu {

struct ValidationMessage {
    bool is_error = false;  // false: a warning
    std::string text;
};

class ValidationSink {
public:
    void add(ValidationMessage message);
    // Removes and returns every message gathered so far.
    std::vector<ValidationMessage> take();
    size_t count() const;
    // Also print each message to stderr as it arrives (on by default).
    void set_echo(bool echo) { echo_ = echo; }

private:
    mutable std::mutex mutex_;
    std::vector<ValidationMessage> messages_;
    bool echo_ = true;
};

// Messages received by every sink of this process so far (the CLI fails on any in tests).
size_t validation_messages_in_process();

}  // namespace s2d::gpu
