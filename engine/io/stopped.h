#pragma once
// Long work (a database build, k-means) that a caller may no longer want: it takes a
// std::stop_token, looks at it between steps small enough to keep the wait short, and throws
// Stopped when asked. Whatever it had finished stays where it keeps finished work (a build's
// resume folder), so the same work started again goes on from there.
#include <stdexcept>
#include <stop_token>

namespace s2d {

class Stopped : public std::runtime_error {
public:
    Stopped() : std::runtime_error("stopped on request") {}
};

inline void throw_if_stopped(const std::stop_token& stop) {
    if (stop.stop_requested()) throw Stopped();
}

}  // namespace s2d
