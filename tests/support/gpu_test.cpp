#include "tests/support/gpu_test.h"

#include <memory>

namespace s2d::testing {

gpu::Context& shared_context() {
    static std::unique_ptr<gpu::Context> context = [] {
        gpu::ContextOptions options;
        options.validation = true;  // tests always run under the validation layer
        return std::make_unique<gpu::Context>(options);
    }();
    return *context;
}

void GpuTest::SetUp() {
    context_ = &shared_context();
    ASSERT_TRUE(context_->validation_enabled());
    context_->validation().take();  // messages from before this test belong to no test
}

void GpuTest::TearDown() {
    std::vector<gpu::ValidationMessage> messages = context_->validation().take();
    for (const gpu::ValidationMessage& m : messages)
        ADD_FAILURE() << "Vulkan validation " << (m.is_error ? "error" : "warning") << ": " << m.text;
}

}  // namespace s2d::testing
