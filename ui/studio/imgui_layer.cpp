#include "ui/studio/imgui_layer.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#define GLFW_INCLUDE_VULKAN
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_vulkan.h>
#include <imgui.h>

#include "engine/gpu/check.h"

namespace s2d::studio {
namespace {

void check_vk(VkResult r) {
    if (r != VK_SUCCESS) throw std::runtime_error(std::string("Dear ImGui's Vulkan backend: ") + gpu::result_name(r));
}

}  // namespace

ImGuiLayer::ImGuiLayer(gpu::Context& context, GLFWwindow* window, VulkanWindow& vulkan_window)
    : window_(vulkan_window) {
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGui::GetIO().IniFilename = nullptr;
    ImGui::StyleColorsLight();
    // High-DPI screens: scale the interface by the window's content scale.
    float sx = 1.0f, sy = 1.0f;
    glfwGetWindowContentScale(window, &sx, &sy);
    if (sx > 1.0f) {
        ImGui::GetIO().FontGlobalScale = sx;
        ImGui::GetStyle().ScaleAllSizes(sx);
    }
    VkDescriptorPoolSize sizes[] = {{VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 16}};
    VkDescriptorPoolCreateInfo pi{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
    pi.flags = VK_DESCRIPTOR_POOL_CREATE_FREE_DESCRIPTOR_SET_BIT;
    pi.maxSets = 16;
    pi.poolSizeCount = 1;
    pi.pPoolSizes = sizes;
    VkDescriptorPool pool = VK_NULL_HANDLE;
    try {
        S2D_VK_CHECK(vkCreateDescriptorPool(context.device(), &pi, nullptr, &pool));
    } catch (...) {
        ImGui::DestroyContext();
        throw;
    }
    pool_ = gpu::UniqueDescriptorPool(context.device(), pool);
    ImGui_ImplGlfw_InitForVulkan(window, true);
    ImGui_ImplVulkan_InitInfo info{};
    info.Instance = context.instance();
    info.PhysicalDevice = context.physical_device();
    info.Device = context.device();
    info.QueueFamily = context.queue_family();
    info.Queue = context.queue();
    info.DescriptorPool = pool;
    info.MinImageCount = 2;
    info.ImageCount = std::max(2u, vulkan_window.image_count());
    info.MSAASamples = VK_SAMPLE_COUNT_1_BIT;
    info.CheckVkResultFn = check_vk;
    ImGui_ImplVulkan_Init(&info, vulkan_window.render_pass());
    try {
        context.submit_and_wait([](VkCommandBuffer cmd) { ImGui_ImplVulkan_CreateFontsTexture(cmd); });
    } catch (...) {
        ImGui_ImplVulkan_Shutdown();
        ImGui_ImplGlfw_Shutdown();
        ImGui::DestroyContext();
        throw;
    }
    ImGui_ImplVulkan_DestroyFontUploadObjects();
}

ImGuiLayer::~ImGuiLayer() {
    window_.wait_idle();
    ImGui_ImplVulkan_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
}

void ImGuiLayer::new_frame() {
    ImGui_ImplVulkan_NewFrame();
    ImGui_ImplGlfw_NewFrame();
}

void ImGuiLayer::record(VkCommandBuffer cmd) { ImGui_ImplVulkan_RenderDrawData(ImGui::GetDrawData(), cmd); }

}  // namespace s2d::studio
