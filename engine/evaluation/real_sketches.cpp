#include "engine/evaluation/real_sketches.h"

#include <algorithm>
#include <cstdio>
#include <set>
#include <sstream>
#include <stdexcept>

#include "engine/contours/view_sphere.h"
#include "engine/retrieval/sketch_encoder.h"
#include "engine/retrieval/whole_object.h"

namespace s2d::evaluation {
namespace {

// The coarse set of views a sketch is tried from: every 45 degrees of azimuth at elevations 0,
// 30 and 60, and straight down, each as its nearest view of the sphere (25 directions).
std::vector<int> search_views(const contours::ViewSphere& sphere) {
    std::set<int> views;
    for (float el : {0.0f, 30.0f, 60.0f})
        for (float az = 0.0f; az < 360.0f; az += 45.0f)
            views.insert(sphere.nearest(contours::direction_from_angles(az, el)));
    views.insert(sphere.nearest(contours::direction_from_angles(0.0f, 90.0f)));
    return {views.begin(), views.end()};
}

}  // namespace

std::optional<database::ObjectClass> sketch_folder_class(const std::string& folder) {
    if (auto c = database::parse_class(folder)) return c;
    static const std::map<std::string, database::ObjectClass> aliases = {
        {"armchair", database::ObjectClass::Chair},     {"floor_lamp", database::ObjectClass::Lamp},
        {"floor lamp", database::ObjectClass::Lamp},    {"table_lamp", database::ObjectClass::Lamp},
        {"tablelamp", database::ObjectClass::Lamp},     {"flying bird", database::ObjectClass::Bird},
        {"standing bird", database::ObjectClass::Bird}, {"airplanes", database::ObjectClass::Airplane},
    };
    auto it = aliases.find(folder);
    if (it == aliases.end()) return std::nullopt;
    return it->second;
}

RealSketchResult evaluate_real_sketches(const retrieval::RetrievalIndex& ix, const std::filesystem::path& dir,
                                        const RealSketchParams& p) {
    namespace fs = std::filesystem;
    if (!fs::is_directory(dir)) throw std::runtime_error(dir.string() + ": not a folder of sketch folders");
    const database::Database& db = ix.db();
    retrieval::SketchEncoder encoder(ix);
    retrieval::WholeObjectIndex whole(ix, p.cache_dir);
    contours::ViewSphere sphere(ix.views());
    const std::vector<int> views =
        p.view ? std::vector<int>{sphere.nearest(contours::direction_from_angles(p.view->x, p.view->y))}
               : search_views(sphere);
    RealSketchResult r;
    std::vector<fs::path> folders;
    for (const fs::directory_entry& e : fs::directory_iterator(dir))
        if (e.is_directory()) folders.push_back(e.path());
    std::sort(folders.begin(), folders.end());
    for (const fs::path& folder : folders) {
        const std::optional<database::ObjectClass> c = sketch_folder_class(folder.filename().string());
        if (!c) {
            r.skipped.push_back(folder.filename().string());
            continue;
        }
        // Of files with the same name, a stroke file wins over SVG strokes, and both over a picture.
        auto preference = [](const fs::path& f) {
            return f.extension() == ".json" ? 0 : f.extension() == ".svg" ? 1 : 2;
        };
        std::map<std::string, fs::path> by_name;
        for (const fs::directory_entry& e : fs::directory_iterator(folder)) {
            const std::string ext = e.path().extension().string();
            if (ext != ".json" && ext != ".svg" && ext != ".png") continue;
            auto [at, fresh] = by_name.emplace(e.path().stem().string(), e.path());
            if (!fresh && preference(e.path()) < preference(at->second)) at->second = e.path();
        }
        for (const auto& [name, path] : by_name) {
            const index::SparseHistogram h = encoder.encode_normalized(encoder.describer().normalize_file(path));
            std::vector<retrieval::ModelMatch> best;
            int best_view = views.front();
            for (int v : views) {
                std::vector<retrieval::ModelMatch> ranked = whole.rank(*c, h, v, p.top);
                if (!ranked.empty() && (best.empty() || ranked.front().score > best.front().score))
                    best = std::move(ranked), best_view = v;
            }
            int own = 0;
            for (const retrieval::ModelMatch& m : best) {
                const database::ObjectClass got = db.models[m.model].object_class;
                own += got == *c;
                ++r.confusion[*c][got];
            }
            r.precision[*c] += best.empty() ? 0.0 : double(own) / double(best.size());  // a sum until the end
            ++r.chosen_views[*c][best_view];
            ++r.sketches[*c];
        }
    }
    for (auto& [c, sum] : r.precision) sum /= double(r.sketches.at(c));
    r.cache_problems = whole.cache_problems();
    if (r.sketches.empty())
        throw std::runtime_error(dir.string() + ": no sketch (.json, .svg or .png) in a folder named after a class");
    return r;
}

std::string real_sketches_markdown(const RealSketchResult& r, const RealSketchParams& p) {
    std::ostringstream out;
    std::vector<database::ObjectClass> seen;
    for (const auto& [c, row] : r.confusion)
        for (const auto& [got, n] : row)
            if (std::find(seen.begin(), seen.end(), got) == seen.end()) seen.push_back(got);
    std::sort(seen.begin(), seen.end());
    out << "| class | sketches | precision@" << p.top << " within its group |";
    for (database::ObjectClass got : seen) out << " " << database::class_name(got) << " in the top " << p.top << " |";
    out << "\n|---|---|---|";
    for (size_t i = 0; i < seen.size(); ++i) out << "---|";
    out << "\n";
    std::map<int, std::pair<double, int>> by_group;
    for (const auto& [c, n] : r.sketches) {
        char buf[64];
        std::snprintf(buf, sizeof buf, "%.2f", r.precision.at(c));
        out << "| " << database::class_name(c) << " | " << n << " | " << buf << " |";
        for (database::ObjectClass got : seen) {
            auto row = r.confusion.find(c);
            int k = row != r.confusion.end() && row->second.count(got) ? row->second.at(got) : 0;
            out << " " << k << " |";
        }
        out << "\n";
        auto& g = by_group[database::class_group(c)];
        g.first += r.precision.at(c) * n;
        g.second += n;
    }
    out << "\n| class group | sketches | precision@" << p.top << " |\n|---|---|---|\n";
    for (const auto& [group, g] : by_group) {
        char buf[96];
        std::snprintf(buf, sizeof buf, "| %s | %d | %.2f |\n", database::class_group_name(group), g.second,
                      g.first / g.second);
        out << buf;
    }
    if (!r.skipped.empty()) {
        out << "\nFolders that name no s2d class, skipped:";
        for (const std::string& s : r.skipped) out << " " << s;
        out << "\n";
    }
    return out.str();
}

}  // namespace s2d::evaluation
