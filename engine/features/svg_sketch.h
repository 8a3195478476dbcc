#pragma once
// Sketches drawn as SVG stroke paths, as sketch sets publish them (the TU-Berlin set of Eitz et
// al. 2012: one <path> per pen stroke, in drawing order, inside nested <g transform=...>).
// Read: <path> (commands M, L, H, V, C, Q, Z, absolute and relative, implicit repeats; curves
// flattened), <line> and <polyline>; <g> transforms translate, scale, rotate and matrix; the
// canvas from the root's viewBox (or width and height). Each subpath is one stroke, in the
// file's order. Drawing elements it cannot turn into strokes (<rect>, <circle>, <text>, ...),
// path commands it does not know (S, T, A) and malformed numbers are refused with the file, the
// element and what is wrong; nothing is skipped silently.
#include <filesystem>
#include <string>

#include "engine/features/strokes.h"

namespace s2d::features {

// Throws SketchError naming the file. Files over 64 MiB and sketches over a million points
// are refused.
Sketch read_svg_sketch(const std::filesystem::path& path);
// The same from text; `origin` names the source in errors.
Sketch parse_svg_sketch(const std::string& text, const std::string& origin);

}  // namespace s2d::features
