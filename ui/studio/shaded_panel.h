#pragma once
// A studio panel drawn by the engine's shaded renderer inside the frame: the design panel (one
// tile) or the gallery's thumbnails (an atlas of tiles). The pictures are recorded into the
// frame's command buffer before its render pass and sampled where they were drawn, so nothing
// is read back or uploaded but the meshes a picture has not drawn before.
#include <vector>

#include "engine/render/shaded_gpu.h"
#include "ui/studio/texture.h"

namespace s2d::studio {

class ShadedPanel {
public:
    // White until the first `draw` (cleared on the device now, so it is never sampled undefined).
    ShadedPanel(TextureSet& set, render::ShadedRendererGpu& renderer, int tile, int columns, int rows);
    // Picture i goes to tile i; the other tiles turn white. Call from the frame's pre-pass recording.
    void draw(VkCommandBuffer commands, const std::vector<render::ShadedPicture>& pictures);
    ShownImage tile(size_t i) const;

private:
    render::ShadedRendererGpu& renderer_;
    render::ShadedTarget target_;
    VkDescriptorSet set_ = VK_NULL_HANDLE;
};

}  // namespace s2d::studio
