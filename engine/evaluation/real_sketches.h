#pragma once
// Real people's sketches of whole objects against the database (docs/evaluation.md):
// a folder with one sub-folder per class (chair, table, ..., or the names of the common sketch
// sets: floor_lamp, "flying bird", armchair, ...), each holding s2d stroke files (.json) or
// line drawings (.png) — a stroke file wins over a picture of the same name. Each sketch ranks
// its class group's models by the whole-object sketch term (whole_object.h) from a given view
// or, by default, from the best of a coarse set of views (the one whose best match scores
// highest); reported: precision@top within the class group (the share of the top results of
// the sketch's own class) per class, and a confusion table of the classes in the top results.
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "engine/retrieval/retrieval.h"

namespace s2d::evaluation {

struct RealSketchParams {
    std::optional<glm::vec2> view;  // azimuth, elevation in degrees; none: search the coarse set
    size_t top = 10;
    std::filesystem::path cache_dir;  // of whole-object drawings (WholeObjectIndex); empty: none
};

struct RealSketchResult {
    std::map<database::ObjectClass, int> sketches;
    std::map<database::ObjectClass, double> precision;  // mean precision@top within the class group
    // true class -> class of a retrieved model -> how many of the top results
    std::map<database::ObjectClass, std::map<database::ObjectClass, int>> confusion;
    std::map<database::ObjectClass, std::map<int, int>> chosen_views;  // true class -> view index -> sketches
    std::vector<std::string> skipped;                                  // sub-folders that name no class of s2d
    std::vector<std::string> cache_problems;  // of the whole-object cache (WholeObjectIndex), to report
};

// The class a sketch-set folder name stands for, if any.
std::optional<database::ObjectClass> sketch_folder_class(const std::string& folder);

// Throws naming the file when a sketch cannot be read or holds no lines, and when `dir` holds
// no sketch of any class.
RealSketchResult evaluate_real_sketches(const retrieval::RetrievalIndex& index, const std::filesystem::path& dir,
                                        const RealSketchParams& params);

std::string real_sketches_markdown(const RealSketchResult& r, const RealSketchParams& p);

}  // namespace s2d::evaluation
