#pragma once
// The studio's window on the engine's Vulkan device: a GLFW window, its surface and swapchain,
// one render pass that ImGui draws into, and the frame loop's synchronisation. One frame is in
// flight at a time (the CPU waits for the previous frame before recording the next), so the
// textures the studio updates between frames are never in use while written. The swapchain is
// rebuilt when the window's size changes and whenever acquire or present report it out of
// date or suboptimal; a minimised window (zero size) waits without drawing.
#include <filesystem>
#include <functional>
#include <vector>

#include <vulkan/vulkan.h>

#include "engine/gpu/buffer.h"
#include "engine/gpu/context.h"
#include "engine/gpu/handle.h"
#include "engine/image/png.h"

struct GLFWwindow;

namespace s2d::studio {

using UniqueRenderPass = gpu::DeviceHandle<VkRenderPass, vkDestroyRenderPass>;
using UniqueFramebuffer = gpu::DeviceHandle<VkFramebuffer, vkDestroyFramebuffer>;

class VulkanWindow {
public:
    VulkanWindow(gpu::Context& context, GLFWwindow* window);
    ~VulkanWindow();
    VulkanWindow(const VulkanWindow&) = delete;
    VulkanWindow& operator=(const VulkanWindow&) = delete;

    VkRenderPass render_pass() const { return render_pass_.get(); }
    uint32_t image_count() const { return uint32_t(images_.size()); }
    VkExtent2D extent() const { return extent_; }
    int swapchain_rebuilds() const { return rebuilds_; }
    // Whether the swapchain lets frames be copied out (screenshots).
    bool can_capture() const { return can_capture_; }

    // Draws one frame: `record` gets a command buffer already inside the render pass.
    // `screenshot`, when not empty, receives the finished frame as a PNG. Returns false when
    // nothing was drawn (minimised).
    bool draw(const std::function<void(VkCommandBuffer)>& before_pass,
              const std::function<void(VkCommandBuffer)>& in_pass, const std::filesystem::path& screenshot = {});
    // Waits for the device to finish every frame.
    void wait_idle();

private:
    void create_swapchain();
    void destroy_swapchain();
    bool recreate_if_resized();
    void save_screenshot(const std::filesystem::path& path);

    gpu::Context& context_;
    GLFWwindow* window_;
    VkSurfaceKHR surface_ = VK_NULL_HANDLE;
    VkSwapchainKHR swapchain_ = VK_NULL_HANDLE;
    VkSurfaceFormatKHR format_{};
    VkExtent2D extent_{0, 0};
    std::vector<VkImage> images_;
    std::vector<gpu::UniqueImageView> views_;
    std::vector<UniqueFramebuffer> framebuffers_;
    UniqueRenderPass render_pass_;
    VkCommandBuffer commands_ = VK_NULL_HANDLE;
    gpu::UniqueSemaphore acquired_, rendered_;
    gpu::UniqueFence frame_done_;
    bool needs_rebuild_ = false;
    bool can_capture_ = false;
    int rebuilds_ = 0;
    // Screenshots: the frame is copied here before it is presented.
    gpu::Buffer readback_;
};

}  // namespace s2d::studio
