#pragma once
// The Vulkan context shared by a test program, with the Khronos validation layer on, and a
// fixture that fails any test during which the layer said anything.
#include <gtest/gtest.h>

#include "engine/gpu/context.h"

namespace s2d::testing {

// Created on first use and kept for the whole program (device creation costs ~100 ms).
gpu::Context& shared_context();

class GpuTest : public ::testing::Test {
protected:
    void SetUp() override;
    void TearDown() override;
    gpu::Context& context() { return *context_; }

private:
    gpu::Context* context_ = nullptr;
};

}  // namespace s2d::testing
