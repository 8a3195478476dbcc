// Views per second of the contour renderer: all 169 views of a mesh, GPU (one submission,
// read back to host memory) against the CPU reference (2 OpenMP threads), same run.
//
//   build/bench/contours_bench [--benchmark_filter=...]
#include <chrono>
#include <filesystem>
#include <memory>

#include <benchmark/benchmark.h>

#include "engine/contours/contour_cpu.h"
#include "engine/contours/contour_renderer.h"
#include "engine/geometry/mesh_io.h"
#include "engine/geometry/primitives.h"

namespace {

using namespace s2d;

gpu::Context& context() {
    static gpu::Context c{gpu::ContextOptions{}};
    return c;
}

struct NamedMesh {
    std::string name;
    contours::ContourMesh mesh;
};

std::vector<NamedMesh>& meshes() {
    static std::vector<NamedMesh> list = [] {
        std::vector<NamedMesh> m;
        m.push_back({"sphere_20k", contours::prepare_contour_mesh(geometry::make_icosphere(1.0f, 5))});
        m.push_back({"torus_9k", contours::prepare_contour_mesh(geometry::make_torus(1.0f, 0.4f, 96, 48))});
        std::filesystem::path psb = std::filesystem::path(S2D_DATASETS_DIR) / "labeled-psb";
        for (auto [category, id] : {std::pair{"Airplane", 61}, {"Chair", 101}, {"Table", 142}}) {
            std::filesystem::path p = psb / category / (std::to_string(id) + ".off");
            if (!std::filesystem::exists(p)) continue;
            geometry::Mesh mesh = geometry::read_off(p);
            m.push_back({std::string("psb_") + category + "_" + std::to_string(id) + "_" +
                             std::to_string(mesh.faces.size() / 1000) + "k",
                         contours::prepare_contour_mesh(mesh)});
        }
        return m;
    }();
    return list;
}

const std::vector<contours::ViewFrame>& views() {
    static contours::ViewSphere sphere(169);
    return sphere.frames();
}

void gpu_views(benchmark::State& state, size_t mesh_index, contours::ViewBatching batching) {
    const NamedMesh& m = meshes()[mesh_index];
    contours::ContourRenderer renderer(context(), contours::ContourParams{}, batching);
    renderer.render(m.mesh, views());  // warm-up: the JIT compiles each pipeline on first use
    double gpu_ms = 0.0;
    for (auto _ : state) {
        auto t0 = std::chrono::steady_clock::now();
        contours::LineImages images = renderer.render(m.mesh, views());
        benchmark::DoNotOptimize(images.pixels.data());
        state.SetIterationTime(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
        gpu_ms += renderer.last_timings().gpu_ms;
    }
    const auto& t = renderer.last_timings();
    state.counters["views/s"] =
        benchmark::Counter(double(views().size()), benchmark::Counter::kIsIterationInvariantRate);
    state.counters["faces"] = double(m.mesh.face_count());
    state.counters["gpu_ms"] = gpu_ms / double(state.iterations());
    state.counters["compute_ms"] = t.compute_ms;
    state.counters["raster_ms"] = t.raster_ms;
    state.counters["readback_ms"] = t.readback_ms;
    state.counters["segments"] = t.segments;
}

void cpu_views(benchmark::State& state, size_t mesh_index) {
    const NamedMesh& m = meshes()[mesh_index];
    for (auto _ : state) {
        auto t0 = std::chrono::steady_clock::now();
        contours::LineImages images = contours::render_contours_cpu(m.mesh, views(), contours::ContourParams{});
        benchmark::DoNotOptimize(images.pixels.data());
        state.SetIterationTime(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    }
    state.counters["views/s"] =
        benchmark::Counter(double(views().size()), benchmark::Counter::kIsIterationInvariantRate);
    state.counters["faces"] = double(m.mesh.face_count());
}

}  // namespace

int main(int argc, char** argv) {
    benchmark::Initialize(&argc, argv);
    benchmark::AddCustomContext("vulkan_device", context().device_info().name);
    for (size_t i = 0; i < meshes().size(); ++i) {
        benchmark::RegisterBenchmark(("contours_169_views/vulkan_layers/" + meshes()[i].name).c_str(), gpu_views, i,
                                     contours::ViewBatching::Layers)
            ->UseManualTime()
            ->Unit(benchmark::kMillisecond)
            ->MinTime(1.0);
        benchmark::RegisterBenchmark(("contours_169_views/vulkan_atlas/" + meshes()[i].name).c_str(), gpu_views, i,
                                     contours::ViewBatching::Atlas)
            ->UseManualTime()
            ->Unit(benchmark::kMillisecond)
            ->MinTime(1.0);
        benchmark::RegisterBenchmark(("contours_169_views/vulkan_compute/" + meshes()[i].name).c_str(), gpu_views, i,
                                     contours::ViewBatching::Compute)
            ->UseManualTime()
            ->Unit(benchmark::kMillisecond)
            ->MinTime(1.0);
        benchmark::RegisterBenchmark(("contours_169_views/cpu_reference/" + meshes()[i].name).c_str(), cpu_views, i)
            ->UseManualTime()
            ->Unit(benchmark::kMillisecond)
            ->MinTime(1.0);
    }
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
}
