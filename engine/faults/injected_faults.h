#pragma once
// Faults injected on purpose, so tests can prove what happens when the disk, the process or
// the device fails at a chosen moment. One point is armed at a time, as "POINT" or
// "POINT:ARG" (the s2d tool arms what the environment variable S2D_INJECT_FAULT says, in
// ui/cli/config); unarmed, every check below is a load and a compare.
//
//   kill-in-write:NAME     the atomic write of a file named NAME writes half of its bytes to
//                          the temporary file, then the process kills itself (SIGKILL)
//   vk-out-of-memory:N     the N-th device memory allocation fails (VK_ERROR_OUT_OF_DEVICE_MEMORY)
//   vk-device-lost:N       the N-th queue submission of the engine loses the device (VK_ERROR_DEVICE_LOST)
//   swapchain:N            the studio's N-th swapchain creation fails (VK_ERROR_SURFACE_LOST_KHR);
//                          the first is the window's own, the later ones rebuilds
//
// N counts the point's calls in this process, from 1; "N+" fails the N-th call and every later
// one. Nothing in a normal run sets the variable.
#include <optional>
#include <string>
#include <string_view>

namespace s2d::faults {

// Arms `spec` ("POINT" or "POINT:ARG"; empty: none). Call once, before other threads start.
void arm_fault(std::string_view spec);

// ARG of the armed point when it is `point` (empty for "POINT" alone), else nullopt.
std::optional<std::string> injected_fault(std::string_view point);

// True when `point` is armed "POINT:N" and this is its N-th call, or "POINT:N+" and this is its
// N-th call or a later one.
bool fail_now(std::string_view point);

}  // namespace s2d::faults
