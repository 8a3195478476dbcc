#pragma once
// A line drawing read from a picture file (PNG or anything stb_image reads): dark lines on a
// light ground, or light lines on a dark one, whichever the picture is.
#include <filesystem>

#include "engine/features/line_image.h"

namespace s2d::features {

// Throws std::runtime_error naming the file when it cannot be read or holds no lines.
LineImage read_line_picture(const std::filesystem::path& path);

}  // namespace s2d::features
