#pragma once
// Dear ImGui on the studio's window: its context and look, the GLFW and Vulkan backends, the
// descriptor pool they draw from and the font texture. Made after the window's render pass
// and gone before it; the backends are shut down with the device idle, also when the studio's
// constructor throws after making them.
#include "engine/gpu/context.h"
#include "engine/gpu/handle.h"
#include "ui/studio/vulkan_window.h"

struct GLFWwindow;

namespace s2d::studio {

class ImGuiLayer {
public:
    // Installs GLFW's callbacks for ImGui before the studio chains its own to them.
    ImGuiLayer(gpu::Context& context, GLFWwindow* window, VulkanWindow& vulkan_window);
    ~ImGuiLayer();
    ImGuiLayer(const ImGuiLayer&) = delete;
    ImGuiLayer& operator=(const ImGuiLayer&) = delete;

    // Starts a frame's UI (after the platform's input for the frame is in).
    void new_frame();
    // Records the frame's UI, built and rendered (ImGui::Render), into the window's pass.
    void record(VkCommandBuffer cmd);

private:
    VulkanWindow& window_;
    gpu::UniqueDescriptorPool pool_;
};

}  // namespace s2d::studio
