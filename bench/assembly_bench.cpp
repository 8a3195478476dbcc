// Assembly of one part (the paper's Table "Response time", assembly column): fit, placement
// (R1-R3), snapping and stitching of a part from one model onto the seat (or fuselage, body)
// of another, per stage. Parts come from the Labeled PSB copy in ../shared/datasets when it
// is there (real meshes of 2k to 30k triangles, cut from single meshes, so with open borders
// to sew), else from the generator.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <filesystem>

#include "database/default_database.h"
#include "database/sources.h"
#include "engine/assembly/assemble.h"

namespace {

using namespace s2d;

struct Case {
    uint32_t base_model, base_part, model, part;
};

std::vector<database::Model>& models() {
    static std::vector<database::Model> m = [] {
        std::filesystem::path psb = std::filesystem::path(S2D_DATASETS_DIR) / "labeled-psb";
        if (std::filesystem::exists(psb)) {
            std::printf("parts from %s\n", psb.c_str());
            return database::import_source({.path = psb, .categories = {"Chair", "Airplane", "Vase"}, .limit = 4}, {},
                                           {})
                .models;
        }
        std::printf("no Labeled PSB copy: parts from the generator\n");
        database::GeneratorParams g;
        g.count = 36;
        return database::build_default_database(g).models;
    }();
    return m;
}

// Each part whose label touches the first part of the next model of its class.
std::vector<Case> cases() {
    std::vector<Case> out;
    const auto& ms = models();
    for (uint32_t a = 0; a < ms.size(); ++a) {
        uint32_t b = a + 1;
        while (b < ms.size() && ms[b].object_class != ms[a].object_class) ++b;
        if (b >= ms.size()) continue;
        for (uint32_t p = 0; p < ms[b].parts.size(); ++p) {
            std::vector<int> n = ms[b].neighbours(int(p));
            if (n.empty()) continue;
            const std::string& base_label = ms[b].parts[size_t(n[0])].label;
            std::vector<int> base = ms[a].parts_labelled(base_label);
            if (base.empty() || ms[b].parts[p].label == base_label) continue;
            out.push_back({a, uint32_t(base[0]), b, p});
        }
    }
    return out;
}

void assemble(benchmark::State& state, Case c) {
    assembly::CanvasView canvas;
    assembly::Design base;
    assembly::AssemblyParams params;
    params.snapping = params.stitching = false;
    assembly::add_part(base, models(), {c.base_model, c.base_part}, canvas, std::nullopt, params);
    assembly::AssemblyReport sum;
    for (auto _ : state) {
        assembly::Design d = base;
        size_t added = assembly::add_part(d, models(), {c.model, c.part}, canvas, std::nullopt).at(0);
        const assembly::AssemblyReport& r = d.parts[added].report;
        sum.fit_ms += r.fit_ms, sum.placement_ms += r.placement_ms, sum.snapping_ms += r.snapping_ms,
            sum.stitching_ms += r.stitching_ms;
        sum.contacts_snapped = r.contacts_snapped, sum.seam_vertices = r.seam_vertices;
        sum.rigidity_error = r.rigidity_error, sum.max_contact_distance = r.max_contact_distance;
    }
    double n = double(state.iterations());
    state.counters["triangles"] = double(models()[c.model].parts[c.part].mesh.faces.size());
    state.counters["fit_ms"] = sum.fit_ms / n;
    state.counters["place_ms"] = sum.placement_ms / n;
    state.counters["snap_ms"] = sum.snapping_ms / n;
    state.counters["stitch_ms"] = sum.stitching_ms / n;
    state.counters["contacts"] = sum.contacts_snapped;
    state.counters["seam_vertices"] = sum.seam_vertices;
    state.counters["rigidity_err"] = sum.rigidity_error;
    state.counters["max_gap"] = sum.max_contact_distance;
}

}  // namespace

int main(int argc, char** argv) {
    for (const Case& c : cases()) {
        const auto& ms = models();
        std::string name =
            "assemble/" + ms[c.model].name + "/" + ms[c.model].parts[c.part].label + "_onto/" + ms[c.base_model].name;
        benchmark::RegisterBenchmark(name.c_str(), assemble, c)->Unit(benchmark::kMillisecond);
    }
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
