#include "ui/studio/shaded_panel.h"

namespace s2d::studio {

ShadedPanel::ShadedPanel(TextureSet& set, render::ShadedRendererGpu& renderer, int tile, int columns, int rows)
    : renderer_(renderer), target_(set.context(), tile, columns, rows, renderer.samples()) {
    set_ = set.allocate_for(target_.picture().view());
    set.context().submit_and_wait([&](VkCommandBuffer cmd) { draw(cmd, {}); });
}

void ShadedPanel::draw(VkCommandBuffer commands, const std::vector<render::ShadedPicture>& pictures) {
    renderer_.record(commands, target_, pictures, render::ShadedUse::Sampled);
}

ShownImage ShadedPanel::tile(size_t i) const {
    const float cw = 1.0f / float(target_.columns()), rh = 1.0f / float(target_.rows());
    const float u = float(i % size_t(target_.columns())) * cw, v = float(i / size_t(target_.columns())) * rh;
    return {set_, u, v, u + cw, v + rh};
}

}  // namespace s2d::studio
