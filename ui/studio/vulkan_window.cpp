#include "ui/studio/vulkan_window.h"

#include <algorithm>
#include <cstring>
#include <stdexcept>

#define GLFW_INCLUDE_VULKAN
#include <GLFW/glfw3.h>

#include <chrono>
#include <cstdio>
#include <thread>

#include "engine/faults/injected_faults.h"
#include "engine/gpu/check.h"
#include "engine/gpu/image.h"

namespace s2d::studio {

VulkanWindow::VulkanWindow(gpu::Context& context, GLFWwindow* window) : context_(context), window_(window) {
    S2D_VK_CHECK(glfwCreateWindowSurface(context.instance(), window, nullptr, &surface_));
    VkBool32 supported = VK_FALSE;
    S2D_VK_CHECK(
        vkGetPhysicalDeviceSurfaceSupportKHR(context.physical_device(), context.queue_family(), surface_, &supported));
    if (!supported) throw std::runtime_error("the Vulkan device cannot present to this window");
    VkDevice d = context.device();
    VkSemaphoreCreateInfo si{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
    VkSemaphore a = VK_NULL_HANDLE, r = VK_NULL_HANDLE;
    S2D_VK_CHECK(vkCreateSemaphore(d, &si, nullptr, &a));
    acquired_ = gpu::UniqueSemaphore(d, a);
    S2D_VK_CHECK(vkCreateSemaphore(d, &si, nullptr, &r));
    rendered_ = gpu::UniqueSemaphore(d, r);
    VkFenceCreateInfo fi{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
    fi.flags = VK_FENCE_CREATE_SIGNALED_BIT;
    VkFence f = VK_NULL_HANDLE;
    S2D_VK_CHECK(vkCreateFence(d, &fi, nullptr, &f));
    frame_done_ = gpu::UniqueFence(d, f);
    commands_ = context.allocate_commands();
    create_swapchain();
}

VulkanWindow::~VulkanWindow() {
    vkDeviceWaitIdle(context_.device());
    destroy_swapchain();
    if (commands_) context_.free_commands(commands_);
    vkDestroySurfaceKHR(context_.instance(), surface_, nullptr);
}

void VulkanWindow::wait_idle() { S2D_VK_CHECK(vkDeviceWaitIdle(context_.device())); }

void VulkanWindow::create_swapchain() {
    VkPhysicalDevice pd = context_.physical_device();
    VkDevice d = context_.device();
    VkSurfaceCapabilitiesKHR caps{};
    S2D_VK_CHECK(vkGetPhysicalDeviceSurfaceCapabilitiesKHR(pd, surface_, &caps));
    int fw = 0, fh = 0;
    glfwGetFramebufferSize(window_, &fw, &fh);
    extent_ = caps.currentExtent.width != UINT32_MAX
                  ? caps.currentExtent
                  : VkExtent2D{std::clamp(uint32_t(fw), caps.minImageExtent.width, caps.maxImageExtent.width),
                               std::clamp(uint32_t(fh), caps.minImageExtent.height, caps.maxImageExtent.height)};
    if (extent_.width == 0 || extent_.height == 0) return;  // minimised: no swapchain until it has a size again

    uint32_t n = 0;
    S2D_VK_CHECK(vkGetPhysicalDeviceSurfaceFormatsKHR(pd, surface_, &n, nullptr));
    std::vector<VkSurfaceFormatKHR> formats(n);
    S2D_VK_CHECK(vkGetPhysicalDeviceSurfaceFormatsKHR(pd, surface_, &n, formats.data()));
    format_ = formats[0];
    for (const VkSurfaceFormatKHR& f : formats)
        if ((f.format == VK_FORMAT_B8G8R8A8_UNORM || f.format == VK_FORMAT_R8G8B8A8_UNORM) &&
            f.colorSpace == VK_COLOR_SPACE_SRGB_NONLINEAR_KHR) {
            format_ = f;
            break;
        }
    S2D_VK_CHECK(vkGetPhysicalDeviceSurfacePresentModesKHR(pd, surface_, &n, nullptr));
    std::vector<VkPresentModeKHR> modes(n);
    S2D_VK_CHECK(vkGetPhysicalDeviceSurfacePresentModesKHR(pd, surface_, &n, modes.data()));
    // Mailbox where there is one (no tearing, no waiting); FIFO, which always exists, otherwise.
    VkPresentModeKHR mode = VK_PRESENT_MODE_FIFO_KHR;
    if (std::find(modes.begin(), modes.end(), VK_PRESENT_MODE_MAILBOX_KHR) != modes.end())
        mode = VK_PRESENT_MODE_MAILBOX_KHR;

    VkSwapchainCreateInfoKHR info{VK_STRUCTURE_TYPE_SWAPCHAIN_CREATE_INFO_KHR};
    info.surface = surface_;
    info.minImageCount = std::max(2u, caps.minImageCount);
    if (caps.maxImageCount) info.minImageCount = std::min(info.minImageCount + 1, caps.maxImageCount);
    info.imageFormat = format_.format;
    info.imageColorSpace = format_.colorSpace;
    info.imageExtent = extent_;
    info.imageArrayLayers = 1;
    info.imageUsage =
        VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | (caps.supportedUsageFlags & VK_IMAGE_USAGE_TRANSFER_SRC_BIT);
    can_capture_ = (caps.supportedUsageFlags & VK_IMAGE_USAGE_TRANSFER_SRC_BIT) != 0;
    info.imageSharingMode = VK_SHARING_MODE_EXCLUSIVE;
    info.preTransform = caps.currentTransform;
    info.compositeAlpha = VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR;
    info.presentMode = mode;
    info.clipped = VK_TRUE;
    // Tests: S2D_INJECT_FAULT=swapchain:N fails the N-th creation (the first is the window's own).
    swapchain_ = VK_NULL_HANDLE;
    const VkResult created = faults::fail_now("swapchain") ? VK_ERROR_SURFACE_LOST_KHR
                                                           : vkCreateSwapchainKHR(d, &info, nullptr, &swapchain_);
    if (created != VK_SUCCESS) gpu::throw_vulkan_error(created, "vkCreateSwapchainKHR", __FILE__, __LINE__);
    S2D_VK_CHECK(vkGetSwapchainImagesKHR(d, swapchain_, &n, nullptr));
    images_.resize(n);
    S2D_VK_CHECK(vkGetSwapchainImagesKHR(d, swapchain_, &n, images_.data()));

    if (!render_pass_) {
        VkAttachmentDescription color{};
        color.format = format_.format;
        color.samples = VK_SAMPLE_COUNT_1_BIT;
        color.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
        color.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
        color.stencilLoadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE;
        color.stencilStoreOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
        color.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
        color.finalLayout = VK_IMAGE_LAYOUT_PRESENT_SRC_KHR;
        VkAttachmentReference ref{0, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL};
        VkSubpassDescription sub{};
        sub.pipelineBindPoint = VK_PIPELINE_BIND_POINT_GRAPHICS;
        sub.colorAttachmentCount = 1;
        sub.pColorAttachments = &ref;
        // The acquired image is written only once the acquire semaphore's wait (at colour output) is done;
        // texture uploads recorded before the pass must be visible to the fragment shader.
        VkSubpassDependency deps[2]{};
        deps[0].srcSubpass = VK_SUBPASS_EXTERNAL;
        deps[0].dstSubpass = 0;
        deps[0].srcStageMask = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT;
        deps[0].dstStageMask = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT;
        deps[0].dstAccessMask = VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT;
        deps[1].srcSubpass = VK_SUBPASS_EXTERNAL;
        deps[1].dstSubpass = 0;
        deps[1].srcStageMask = VK_PIPELINE_STAGE_TRANSFER_BIT;
        deps[1].dstStageMask = VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT;
        deps[1].srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
        deps[1].dstAccessMask = VK_ACCESS_SHADER_READ_BIT;
        VkRenderPassCreateInfo rp{VK_STRUCTURE_TYPE_RENDER_PASS_CREATE_INFO};
        rp.attachmentCount = 1;
        rp.pAttachments = &color;
        rp.subpassCount = 1;
        rp.pSubpasses = &sub;
        rp.dependencyCount = 2;
        rp.pDependencies = deps;
        VkRenderPass pass = VK_NULL_HANDLE;
        S2D_VK_CHECK(vkCreateRenderPass(d, &rp, nullptr, &pass));
        render_pass_ = UniqueRenderPass(d, pass);
    }
    for (VkImage image : images_) {
        views_.push_back(
            gpu::create_image_view(d, image, format_.format, VK_IMAGE_VIEW_TYPE_2D, VK_IMAGE_ASPECT_COLOR_BIT));
        VkImageView view = views_.back().get();
        VkFramebufferCreateInfo fb{VK_STRUCTURE_TYPE_FRAMEBUFFER_CREATE_INFO};
        fb.renderPass = render_pass_.get();
        fb.attachmentCount = 1;
        fb.pAttachments = &view;
        fb.width = extent_.width;
        fb.height = extent_.height;
        fb.layers = 1;
        VkFramebuffer framebuffer = VK_NULL_HANDLE;
        S2D_VK_CHECK(vkCreateFramebuffer(d, &fb, nullptr, &framebuffer));
        framebuffers_.emplace_back(d, framebuffer);
    }
}

void VulkanWindow::destroy_swapchain() {
    framebuffers_.clear();
    views_.clear();
    images_.clear();
    if (swapchain_) vkDestroySwapchainKHR(context_.device(), swapchain_, nullptr);
    swapchain_ = VK_NULL_HANDLE;
}

bool VulkanWindow::recreate_if_resized() {
    int w = 0, h = 0;
    glfwGetFramebufferSize(window_, &w, &h);
    bool resized = swapchain_ && (uint32_t(w) != extent_.width || uint32_t(h) != extent_.height);
    if (!needs_rebuild_ && !resized && swapchain_) return true;
    if (w == 0 || h == 0) return false;  // minimised
    wait_idle();
    destroy_swapchain();
    // A rebuild may fail for a moment (a surface the window system is busy with); it is tried
    // again a few times, a little later each time, before the failure ends the studio.
    constexpr int kAttempts = 4;
    for (int attempt = 1;; ++attempt) {
        try {
            create_swapchain();
            break;
        } catch (const gpu::VulkanError& e) {
            destroy_swapchain();
            if (attempt == kAttempts)
                throw gpu::VulkanError(e.result(), "the window's swapchain could not be rebuilt (" +
                                                       std::to_string(kAttempts) + " tries): " + e.what());
            std::fprintf(stderr, "s2d studio: rebuilding the swapchain failed (try %d of %d), trying again: %s\n",
                         attempt, kAttempts, e.what());
            std::this_thread::sleep_for(std::chrono::milliseconds(50 * attempt));
        }
    }
    needs_rebuild_ = false;
    ++rebuilds_;
    return swapchain_ != VK_NULL_HANDLE;
}

bool VulkanWindow::draw(const std::function<void(VkCommandBuffer)>& before_pass,
                        const std::function<void(VkCommandBuffer)>& in_pass, const std::filesystem::path& screenshot) {
    VkDevice d = context_.device();
    VkFence fence = frame_done_.get();
    S2D_VK_CHECK(vkWaitForFences(d, 1, &fence, VK_TRUE, UINT64_MAX));
    if (!recreate_if_resized()) return false;
    uint32_t index = 0;
    VkResult r = vkAcquireNextImageKHR(d, swapchain_, UINT64_MAX, acquired_.get(), VK_NULL_HANDLE, &index);
    if (r == VK_ERROR_OUT_OF_DATE_KHR) {
        needs_rebuild_ = true;
        return false;
    }
    if (r == VK_SUBOPTIMAL_KHR)
        needs_rebuild_ = true;  // draw this one, rebuild before the next
    else
        S2D_VK_CHECK(r);
    S2D_VK_CHECK(vkResetFences(d, 1, &fence));

    S2D_VK_CHECK(vkResetCommandBuffer(commands_, 0));
    VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
    S2D_VK_CHECK(vkBeginCommandBuffer(commands_, &begin));
    before_pass(commands_);
    VkClearValue clear{};
    clear.color = {{0.93f, 0.93f, 0.94f, 1.0f}};
    VkRenderPassBeginInfo rp{VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO};
    rp.renderPass = render_pass_.get();
    rp.framebuffer = framebuffers_[index].get();
    rp.renderArea.extent = extent_;
    rp.clearValueCount = 1;
    rp.pClearValues = &clear;
    vkCmdBeginRenderPass(commands_, &rp, VK_SUBPASS_CONTENTS_INLINE);
    in_pass(commands_);
    vkCmdEndRenderPass(commands_);

    bool capture = !screenshot.empty() && can_capture_;
    if (capture) {
        VkDeviceSize size = VkDeviceSize(extent_.width) * extent_.height * 4;
        if (size > readback_.size())
            readback_ = gpu::Buffer(context_, size, VK_BUFFER_USAGE_TRANSFER_DST_BIT, gpu::MemoryKind::Readback);
        VkImageMemoryBarrier to_copy{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER};
        to_copy.srcAccessMask = VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT;
        to_copy.dstAccessMask = VK_ACCESS_TRANSFER_READ_BIT;
        to_copy.oldLayout = VK_IMAGE_LAYOUT_PRESENT_SRC_KHR;
        to_copy.newLayout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
        to_copy.srcQueueFamilyIndex = to_copy.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
        to_copy.image = images_[index];
        to_copy.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
        vkCmdPipelineBarrier(commands_, VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT,
                             0, 0, nullptr, 0, nullptr, 1, &to_copy);
        VkBufferImageCopy region{};
        region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
        region.imageExtent = {extent_.width, extent_.height, 1};
        vkCmdCopyImageToBuffer(commands_, images_[index], VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, readback_.handle(), 1,
                               &region);
        VkImageMemoryBarrier back = to_copy;
        back.srcAccessMask = VK_ACCESS_TRANSFER_READ_BIT;
        back.dstAccessMask = 0;
        back.oldLayout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
        back.newLayout = VK_IMAGE_LAYOUT_PRESENT_SRC_KHR;
        vkCmdPipelineBarrier(commands_, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_BOTTOM_OF_PIPE_BIT, 0, 0,
                             nullptr, 0, nullptr, 1, &back);
    }
    S2D_VK_CHECK(vkEndCommandBuffer(commands_));

    VkPipelineStageFlags wait_stage = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT;
    VkSemaphore acquired = acquired_.get(), rendered = rendered_.get();
    VkSubmitInfo submit{VK_STRUCTURE_TYPE_SUBMIT_INFO};
    submit.waitSemaphoreCount = 1;
    submit.pWaitSemaphores = &acquired;
    submit.pWaitDstStageMask = &wait_stage;
    submit.commandBufferCount = 1;
    submit.pCommandBuffers = &commands_;
    submit.signalSemaphoreCount = 1;
    submit.pSignalSemaphores = &rendered;
    // Tests: S2D_INJECT_FAULT=vk-device-lost:N (counted with the engine's submissions).
    const VkResult submitted =
        faults::fail_now("vk-device-lost") ? VK_ERROR_DEVICE_LOST : vkQueueSubmit(context_.queue(), 1, &submit, fence);
    if (submitted != VK_SUCCESS) gpu::throw_vulkan_error(submitted, "vkQueueSubmit", __FILE__, __LINE__);

    VkPresentInfoKHR present{VK_STRUCTURE_TYPE_PRESENT_INFO_KHR};
    present.waitSemaphoreCount = 1;
    present.pWaitSemaphores = &rendered;
    present.swapchainCount = 1;
    present.pSwapchains = &swapchain_;
    present.pImageIndices = &index;
    r = vkQueuePresentKHR(context_.queue(), &present);
    if (r == VK_ERROR_OUT_OF_DATE_KHR || r == VK_SUBOPTIMAL_KHR)
        needs_rebuild_ = true;
    else
        S2D_VK_CHECK(r);
    if (capture) save_screenshot(screenshot);
    return true;
}

void VulkanWindow::save_screenshot(const std::filesystem::path& path) {
    VkFence fence = frame_done_.get();
    S2D_VK_CHECK(vkWaitForFences(context_.device(), 1, &fence, VK_TRUE, UINT64_MAX));
    readback_.invalidate();
    const void* mapped = readback_.mapped();
    image::Image8 img(int(extent_.width), int(extent_.height), 3);
    const uint8_t* src = static_cast<const uint8_t*>(mapped);
    bool bgr = format_.format == VK_FORMAT_B8G8R8A8_UNORM || format_.format == VK_FORMAT_B8G8R8A8_SRGB;
    for (size_t i = 0; i < size_t(extent_.width) * extent_.height; ++i)
        for (int c = 0; c < 3; ++c) img.pixels[i * 3 + size_t(c)] = src[i * 4 + size_t(bgr ? 2 - c : c)];
    image::write_png(path, img);
}

}  // namespace s2d::studio
