// Retrieval at scale: for each database given, its file size, its load time (the file
// read, then the retrieval index: TF-IDF histograms and inverted indexes), the memory that takes,
// and the time of one part retrieval as the studio does it: a simulated human sketch of a chair
// back encoded by the database's own describe pipeline (normalising, thinning, GALF, word
// assignment, TF-IDF), then Eq. 1 with a seat and legs placed as context. Every 10th query is
// also answered by retrieve_brute_force (each candidate scored one at a time), which must rank
// the same, and timed: the reference the search's speed is given against.
//   scale_bench DB.s2db... [--queries N] [--json FILE] [--plot FILE.png]
// bench/scale/run.sh builds the 300 to 10,000-model collections and runs this on them.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

#include <malloc.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include "engine/contours/view_sphere.h"
#include "engine/database/store.h"
#include "engine/evaluation/human_sketch.h"
#include "engine/image/draw.h"
#include "engine/image/text.h"
#include "engine/retrieval/retrieval.h"
#include "engine/retrieval/sketch_encoder.h"

namespace {

using namespace s2d;
using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

// Resident memory of this process, in bytes (/proc/self/statm).
double resident_bytes() {
    std::ifstream in("/proc/self/statm");
    size_t pages = 0, resident = 0;
    in >> pages >> resident;
    return double(resident) * double(::sysconf(_SC_PAGESIZE));
}

double percentile(std::vector<double> v, double q) {
    std::sort(v.begin(), v.end());
    const double at = q * double(v.size() - 1);
    const size_t lo = size_t(std::floor(at)), hi = std::min(v.size() - 1, lo + 1);
    return v[lo] + (v[hi] - v[lo]) * (at - double(lo));
}

struct Row {
    std::string file;
    size_t models = 0, parts = 0, drawings = 0, views = 0;
    double file_bytes = 0, read_s = 0, index_s = 0, memory_bytes = 0;
    double median_ms = 0, p95_ms = 0, encode_median_ms = 0;
    double reference_median_ms = 0;  // retrieve_brute_force on the same queries, encoding excluded
    double search_median_ms = 0;     // retrieve() alone, encoding excluded
    size_t queries = 0, reference_queries = 0;
};

Row measure(const std::string& file, size_t queries) {
    Row r;
    r.file = file;
    std::error_code ec;
    r.file_bytes = double(std::filesystem::file_size(file, ec));
    // What an earlier database freed goes back to the system first, so the growth is this one's.
    ::malloc_trim(0);
    const double before = resident_bytes();
    auto t0 = Clock::now();
    database::Database db = database::read_database(file);
    r.read_s = seconds_since(t0);
    if (!db.views) throw std::runtime_error(file + ": no views (build it with --views N)");
    t0 = Clock::now();
    retrieval::RetrievalIndex index(db);
    r.index_s = seconds_since(t0);
    r.memory_bytes = resident_bytes() - before;
    r.models = db.models.size();
    r.parts = index.part_count();
    r.views = size_t(index.views());
    r.drawings = r.parts * (r.views + 4);

    // The sketches: chair backs of the database's own chairs, drawn as a person would from view 0.
    retrieval::SketchEncoder encoder(index);
    contours::ViewSphere sphere(index.views());
    std::vector<features::Sketch> sketches;
    std::vector<retrieval::PartRef> placed;
    for (uint32_t m = 0; m < db.models.size() && sketches.size() < 64; ++m) {
        const database::Model& model = db.models[m];
        if (model.object_class != database::ObjectClass::Chair) continue;
        for (uint32_t k = 0; k < model.parts.size(); ++k) {
            if (model.parts[k].label == "back") {
                assembly::CanvasView canvas;
                canvas.frame = sphere[0];
                sketches.push_back(evaluation::human_sketch(model.parts[k].mesh, canvas, {}, m));
            }
            if (placed.size() < 2)  // a seat and legs of the first chair
                if (model.parts[k].label == "seat" || model.parts[k].label == "legs") placed.push_back({m, k});
        }
    }
    if (sketches.empty()) throw std::runtime_error(file + ": no chair backs to sketch");
    std::vector<double> total, encode, search, reference;
    for (size_t i = 0; i < queries; ++i) {
        const auto start = Clock::now();
        retrieval::Query q;
        q.object_class = database::ObjectClass::Chair;
        q.label = "back";
        q.view = 0;
        q.sketch = encoder.encode(sketches[i % sketches.size()]);
        const double encoded = seconds_since(start);
        q.placed = placed;
        const auto searched = Clock::now();
        std::vector<retrieval::Candidate> found = retrieval::retrieve(index, q);
        if (found.empty()) throw std::runtime_error(file + ": a query found nothing");
        total.push_back(1e3 * seconds_since(start));
        search.push_back(1e3 * seconds_since(searched));
        encode.push_back(1e3 * encoded);
        // The reference, every 10th query: every candidate scored by Eq. 1 one at a time. It
        // must give the same ranking, part for part and score for score.
        if (i % 10 == 0) {
            const auto t = Clock::now();
            std::vector<retrieval::Candidate> brute = retrieval::retrieve_brute_force(index, q);
            reference.push_back(1e3 * seconds_since(t));
            bool same = brute.size() == found.size();
            for (size_t k = 0; same && k < brute.size(); ++k)
                same = brute[k].part == found[k].part && brute[k].score == found[k].score;
            if (!same)
                throw std::runtime_error(file + ": query " + std::to_string(i) +
                                         " ranks differently from the brute-force reference");
        }
    }
    r.queries = queries;
    r.median_ms = percentile(total, 0.5);
    r.p95_ms = percentile(total, 0.95);
    r.encode_median_ms = percentile(encode, 0.5);
    r.search_median_ms = percentile(search, 0.5);
    r.reference_median_ms = percentile(reference, 0.5);
    r.reference_queries = reference.size();
    return r;
}

// Two panels over the number of models (log scale): retrieval per part (median, 95th
// percentile) with the targets, and the load time and index memory.
void write_plot(const std::string& path, const std::vector<Row>& rows) {
    const int panel_w = 380, panel_h = 240, left = 60, top = 50, gap = 90;
    image::Image8 im(left + 2 * (panel_w + gap), top + panel_h + 80, 3, 255);
    const uint8_t ink[3] = {40, 40, 40}, grid[3] = {215, 215, 215}, blue[3] = {40, 90, 200}, red[3] = {200, 60, 40},
                  green[3] = {40, 150, 80}, target[3] = {200, 110, 110};
    image::draw_text(im, left, 10, "retrieval at scale (2 cores; docs/distributed-builds.md)", 2, ink);
    double x_lo = 1e9, x_hi = 0;
    for (const Row& r : rows) x_lo = std::min(x_lo, double(r.models)), x_hi = std::max(x_hi, double(r.models));
    x_lo = std::max(1.0, x_lo / 1.3), x_hi = std::max(x_lo * 2, x_hi * 1.3);
    auto panel = [&](int px, const std::string& title, double y_max,
                     const std::vector<std::pair<const uint8_t*, std::vector<double>>>& series,
                     const std::vector<std::string>& names, double target_value) {
        image::draw_text(im, px, top - 16, title, 1, ink);
        const int y1 = top + panel_h;
        auto to_x = [&](double models) {
            return px + int(double(panel_w) * std::log(models / x_lo) / std::log(x_hi / x_lo));
        };
        auto to_y = [&](double v) { return y1 - int(double(panel_h) * std::min(v, y_max) / y_max); };
        for (int g = 0; g <= 4; ++g) {
            const int y = y1 - g * panel_h / 4;
            for (int x = px; x < px + panel_w; ++x) image::put_pixel(im, x, y, grid);
            char label[16];
            std::snprintf(label, sizeof label, "%.4g", y_max * g / 4.0);
            image::draw_text(im, px - 8 - image::text_width(label, 1), y - 4, label, 1, ink);
        }
        if (target_value > 0)
            for (int x = px; x < px + panel_w; x += 3) image::put_pixel(im, x, to_y(target_value), target);
        for (const Row& r : rows) {
            char label[16];
            std::snprintf(label, sizeof label, "%zu", r.models);
            image::draw_text(im, to_x(double(r.models)) - image::text_width(label, 1) / 2, y1 + 8, label, 1, ink);
        }
        image::draw_text(im, px + panel_w / 2 - 20, y1 + 24, "models", 1, ink);
        for (size_t s = 0; s < series.size(); ++s) {
            const auto& [colour, values] = series[s];
            for (size_t i = 0; i < rows.size(); ++i) {
                const int x = to_x(double(rows[i].models)), y = to_y(values[i]);
                image::draw_marker(im, x, y, 2, colour);
                if (i) image::draw_line(im, to_x(double(rows[i - 1].models)), to_y(values[i - 1]), x, y, colour);
            }
            image::draw_marker(im, px + 10 + int(s) * 150, y1 + 48, 3, colour);
            image::draw_text(im, px + 20 + int(s) * 150, y1 + 44, names[s], 1, ink);
        }
    };
    std::vector<double> median, p95, reference, load, memory;
    for (const Row& r : rows) {
        median.push_back(r.median_ms), p95.push_back(r.p95_ms), reference.push_back(r.reference_median_ms);
        load.push_back(r.read_s + r.index_s), memory.push_back(r.memory_bytes / 1e9);
    }
    double y_ret = 40;
    for (size_t i = 0; i < rows.size(); ++i)
        y_ret = std::max({y_ret, std::ceil(p95[i] / 10) * 10, std::ceil(reference[i] / 10) * 10});
    panel(left, "retrieval per part, ms (dotted: 20 ms median target)", y_ret,
          {{blue, median}, {red, p95}, {ink, reference}}, {"median", "95th percentile", "brute force (search only)"},
          20.0);
    double y_load = 1;
    for (size_t i = 0; i < rows.size(); ++i) y_load = std::max({y_load, std::ceil(load[i]), std::ceil(memory[i])});
    panel(left + panel_w + gap, "load (s) and index memory (GB)", y_load, {{green, load}, {blue, memory}},
          {"load, s", "memory, GB"}, 0.0);
    image::write_png(path, im);
}

}  // namespace

int main(int argc, char** argv) {
    std::vector<std::string> files;
    size_t queries = 200;
    std::string json_path, plot_path;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--queries" && i + 1 < argc)
            queries = std::stoul(argv[++i]);
        else if (a == "--json" && i + 1 < argc)
            json_path = argv[++i];
        else if (a == "--plot" && i + 1 < argc)
            plot_path = argv[++i];
        else if (a.rfind("--", 0) == 0) {
            std::fprintf(stderr, "scale_bench: unknown option %s (--queries N, --json FILE, --plot FILE.png)\n",
                         a.c_str());
            return 2;
        } else
            files.push_back(a);
    }
    if (files.empty() || queries == 0) {
        std::fprintf(stderr, "usage: scale_bench DB.s2db... [--queries N] [--json FILE] [--plot FILE.png]\n");
        return 2;
    }
    std::vector<Row> rows;
    nlohmann::json out = nlohmann::json::array();
    std::printf(
        "| models | parts | views | drawings | file | read | index | memory | retrieval median | p95 | of it, encoding "
        "| search alone | brute-force reference | speed-up |\n");
    std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
    try {
        for (const std::string& f : files) {
            Row r = measure(f, queries);
            std::printf(
                "| %zu | %zu | %zu | %zu | %.1f MB | %.2f s | %.2f s | %.0f MB | %.2f ms | %.2f ms | %.2f ms | %.2f ms "
                "| %.1f ms | %.0fx |\n",
                r.models, r.parts, r.views, r.drawings, r.file_bytes / 1e6, r.read_s, r.index_s, r.memory_bytes / 1e6,
                r.median_ms, r.p95_ms, r.encode_median_ms, r.search_median_ms, r.reference_median_ms,
                r.reference_median_ms / r.search_median_ms);
            std::fflush(stdout);
            out.push_back({{"file", r.file},
                           {"models", r.models},
                           {"parts", r.parts},
                           {"views", r.views},
                           {"drawings", r.drawings},
                           {"file_bytes", r.file_bytes},
                           {"read_s", r.read_s},
                           {"index_s", r.index_s},
                           {"memory_bytes", r.memory_bytes},
                           {"queries", r.queries},
                           {"median_ms", r.median_ms},
                           {"p95_ms", r.p95_ms},
                           {"encode_median_ms", r.encode_median_ms},
                           {"search_median_ms", r.search_median_ms},
                           {"reference_median_ms", r.reference_median_ms},
                           {"reference_queries", r.reference_queries}});
            rows.push_back(r);
        }
    } catch (const std::exception& e) {
        std::fprintf(stderr, "scale_bench: %s\n", e.what());
        return 1;
    }
    if (!json_path.empty()) std::ofstream(json_path) << out.dump(2) << "\n";
    if (!plot_path.empty()) write_plot(plot_path, rows);
    return 0;
}
