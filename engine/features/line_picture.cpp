#include "engine/features/line_picture.h"

#include <stdexcept>

#include "engine/image/png.h"

namespace s2d::features {

LineImage read_line_picture(const std::filesystem::path& path) {
    image::Image8 im = image::read_image(path, 1);
    double mean = 0.0;
    for (uint8_t p : im.pixels) mean += p;
    mean /= double(im.pixels.size());
    const bool dark_lines = mean > 127.0;  // a mostly light picture draws its lines dark
    LineImage out(im.width, im.height);
    for (size_t i = 0; i < im.pixels.size(); ++i)
        out.pixels[i] = (dark_lines ? im.pixels[i] < 128 : im.pixels[i] >= 128) ? 255 : 0;
    if (out.empty_of_lines()) throw std::runtime_error(path.string() + ": the image has no lines");
    return out;
}

}  // namespace s2d::features
