#pragma once
// What a refused step, script or session file throws: the message says what is wrong and where.
#include <stdexcept>

namespace s2d::session {

class SessionError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

}  // namespace s2d::session
