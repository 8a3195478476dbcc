// The Vulkan context: device choice, errors, buffers, timestamps, and the validation sink.
#include <cstring>

#include <gtest/gtest.h>

#include "engine/gpu/buffer.h"
#include "engine/gpu/check.h"
#include "engine/gpu/image.h"
#include "engine/gpu/timer.h"
#include "shaders/registry.h"
#include "tests/support/gpu_test.h"

namespace s2d {
namespace {

using testing::GpuTest;

TEST_F(GpuTest, PicksAUsableDevice) {
    const gpu::DeviceInfo& info = context().device_info();
    EXPECT_TRUE(info.usable);
    EXPECT_FALSE(info.name.empty());
    EXPECT_GE(context().properties().apiVersion, VK_API_VERSION_1_3);
    EXPECT_GT(context().timestamp_period_ns(), 0.0);
}

TEST(GpuDevices, ListIncludesCpuDevicesAndSelectorsWork) {
    std::vector<gpu::DeviceInfo> devices = gpu::list_devices();
    ASSERT_FALSE(devices.empty());
    // Choosing by index and by a name substring gives that device.
    if (!devices.back().usable)
        GTEST_SKIP() << devices.back().name << " is not usable by s2d: " << devices.back().unusable_reason;
    gpu::ContextOptions by_index;
    by_index.device_selector = std::to_string(devices.back().index);
    {
        gpu::Context c(by_index);
        EXPECT_EQ(c.device_info().name, devices.back().name);
        gpu::ContextOptions by_name;
        by_name.device_selector = devices.back().name.substr(0, 4);
        gpu::Context d(by_name);
        EXPECT_EQ(d.device_info().name.substr(0, 4), devices.back().name.substr(0, 4));
    }
}

TEST(GpuDevices, UnknownSelectorIsAClearError) {
    gpu::ContextOptions options;
    options.device_selector = "no-such-gpu-xyz";
    try {
        gpu::Context c(options);
        FAIL() << "expected NoDeviceError";
    } catch (const gpu::NoDeviceError& e) {
        EXPECT_NE(std::string(e.what()).find("no Vulkan device matches 'no-such-gpu-xyz'"), std::string::npos)
            << e.what();
    }
    options.device_selector = "999";
    EXPECT_THROW(gpu::Context c(options), gpu::NoDeviceError);
}

TEST(GpuCheck, FailureCarriesCallResultFileAndLine) {
    try {
        S2D_VK_CHECK(VK_ERROR_OUT_OF_DEVICE_MEMORY);
        FAIL();
    } catch (const gpu::VulkanError& e) {
        std::string what = e.what();
        EXPECT_EQ(e.result(), VK_ERROR_OUT_OF_DEVICE_MEMORY);
        EXPECT_NE(what.find("VK_ERROR_OUT_OF_DEVICE_MEMORY failed with VK_ERROR_OUT_OF_DEVICE_MEMORY"),
                  std::string::npos);
        EXPECT_NE(what.find("gpu_context_test.cpp:"), std::string::npos) << what;
    }
    EXPECT_EQ(gpu::result_name(VkResult(-12345)), "VkResult(-12345)");
}

TEST_F(GpuTest, BufferFillCopyReadback) {
    const VkDeviceSize n = 1 << 16;
    gpu::Buffer device_buffer(context(), n * 4, 0, gpu::MemoryKind::DeviceLocal);
    gpu::Buffer readback(context(), n * 4, 0, gpu::MemoryKind::Readback);
    gpu::GpuTimer timer(context(), 2);
    EXPECT_NE(device_buffer.address(), 0u);
    context().submit_and_wait([&](VkCommandBuffer cmd) {
        timer.reset(cmd);
        timer.stamp(cmd, 0, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT);
        vkCmdFillBuffer(cmd, device_buffer.handle(), 0, VK_WHOLE_SIZE, 0xC0FFEE11u);
        gpu::memory_barrier(cmd, VK_PIPELINE_STAGE_2_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                            VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_READ_BIT);
        VkBufferCopy region{0, 0, n * 4};
        vkCmdCopyBuffer(cmd, device_buffer.handle(), readback.handle(), 1, &region);
        gpu::memory_barrier(cmd, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                            VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT);
        timer.stamp(cmd, 1, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT);
    });
    readback.invalidate();
    for (uint32_t v : readback.as<uint32_t>()) ASSERT_EQ(v, 0xC0FFEE11u);
    std::vector<double> ms = timer.read_ms(2);
    EXPECT_GE(ms[1], 0.0);
}

TEST_F(GpuTest, ValidationSinkCatchesMisuse) {
    // A deliberately invalid call must reach the sink: proof that the fixture's check is live.
    context().validation().set_echo(false);
    gpu::Buffer a(context(), 256, 0, gpu::MemoryKind::DeviceLocal);
    context().submit_and_wait([&](VkCommandBuffer cmd) {
        vkCmdFillBuffer(cmd, a.handle(), 3, 8, 0);  // offset not a multiple of 4: invalid usage
    });
    std::vector<gpu::ValidationMessage> messages = context().validation().take();
    context().validation().set_echo(true);
    ASSERT_FALSE(messages.empty());
    EXPECT_TRUE(messages[0].is_error);
}

TEST(Shaders, EveryModuleIsEmbedded) {
    ASSERT_GE(shaders::all().size(), 6u);
    for (const shaders::Module* m : shaders::all()) {
        ASSERT_GE(m->words.size(), 5u) << m->name;
        EXPECT_EQ(m->words[0], 0x07230203u) << m->name;  // SPIR-V magic
    }
    EXPECT_NE(shaders::find("contour_perview.comp"), nullptr);
    EXPECT_EQ(shaders::find("nope.comp"), nullptr);
}

}  // namespace
}  // namespace s2d
