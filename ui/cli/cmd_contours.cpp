// s2d contours MESH --out DIR: the suggestive-contour drawings of a mesh from the view sphere,
// one PNG per view and a contact sheet of all of them.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>

#include "engine/gpu/backend.h"
#include "engine/contours/contour_cpu.h"
#include "engine/contours/contour_renderer.h"
#include "engine/geometry/mesh_io.h"
#include "engine/image/png.h"
#include "ui/cli/builtin_meshes.h"
#include "ui/cli/commands.h"
#include "ui/cli/config.h"

namespace s2d::cli {
namespace {

struct ContoursOptions {
    std::string mesh;
    std::string out;
    int views = 169;
    int view = -1;
    int sheet_tile = 160;
    std::string backend = "vulkan";
    bool allow_degenerate = false;
    contours::ContourParams params;
};

int run(const ContoursOptions& o, const GlobalOptions& global) {
    if (o.views < 1 || o.views > 2048) throw std::invalid_argument("--views must be within 1..2048");
    if (o.view >= o.views)
        throw std::invalid_argument("--view " + std::to_string(o.view) + " is not below --views " +
                                    std::to_string(o.views));
    std::filesystem::path out_dir(o.out);
    prepare_output_dir(out_dir);

    geometry::Mesh mesh;
    if (auto builtin = builtin_mesh(o.mesh)) {
        mesh = std::move(*builtin);
    } else {
        geometry::MeshReadOptions read_options;
        read_options.allow_degenerate = o.allow_degenerate;
        geometry::MeshReadReport report;
        mesh = geometry::read_mesh(o.mesh, read_options, &report);
        for (const std::string& w : report.warnings) std::fprintf(stderr, "s2d: warning: %s\n", w.c_str());
    }
    auto t0 = std::chrono::steady_clock::now();
    contours::ContourMesh prepared = contours::prepare_contour_mesh(mesh);
    auto t1 = std::chrono::steady_clock::now();

    contours::ViewSphere sphere(o.views);
    std::vector<contours::ViewFrame> frames = sphere.frames();
    if (o.view >= 0) frames = {sphere[o.view]};

    contours::LineImages images;
    std::string device = "the CPU (OpenMP)";
    const gpu::Backend requested = gpu::parse_backend(o.backend);
    std::unique_ptr<gpu::Context> context =
        gpu::open_device_for(requested, context_options_from_environment(global.device), "the contours");
    const gpu::Backend backend = gpu::resolve_unmeasured(requested, context.get());
    auto t_start = std::chrono::steady_clock::now();
    if (backend == gpu::Backend::Cpu) {
        images = contours::render_contours_cpu(prepared, frames, o.params);
    } else {
        device = context->device_info().name + " (Vulkan)";
        contours::ContourRenderer renderer(*context, o.params);
        images = renderer.render(prepared, frames);
    }
    auto t2 = std::chrono::steady_clock::now();

    std::vector<std::span<const uint8_t>> masks;
    for (int i = 0; i < images.views; ++i) {
        int index = o.view >= 0 ? o.view : i;
        char name[32];
        std::snprintf(name, sizeof name, "view_%03d.png", index);
        image::write_png(out_dir / name, image::mask_to_drawing(images.view(i), images.size));
        masks.push_back(images.view(i));
    }
    int columns = int(std::ceil(std::sqrt(double(masks.size()))));
    image::write_png(out_dir / "contact_sheet.png", image::contact_sheet(masks, images.size, o.sheet_tile, columns));

    auto ms = [](auto a, auto b) { return std::chrono::duration<double, std::milli>(b - a).count(); };
    std::printf("%s: %zu vertices, %zu faces%s; %d views of %dx%d on %s\n", o.mesh.c_str(), mesh.positions.size(),
                mesh.faces.size(), prepared.closed ? "" : " (open)", images.views, images.size, images.size,
                device.c_str());
    std::printf("feature size %.4g (rtsc's; the bounding radius is %.4g), suggestive contours where D_w kr > %.4g\n",
                prepared.feature_size, prepared.radius, contours::contour_setup(prepared, o.params).sc_threshold);
    std::printf(
        "curvature %.1f ms, contours %.1f ms (%.0f views/s, pipeline set-up included); wrote %d PNGs and "
        "contact_sheet.png to %s\n",
        ms(t0, t1), ms(t_start, t2), 1000.0 * images.views / ms(t_start, t2), images.views, out_dir.string().c_str());
    return 0;
}

}  // namespace

void add_contours_command(CLI::App& app, const GlobalOptions& global, Action& action) {
    auto o = std::make_shared<ContoursOptions>();
    CLI::App* cmd =
        app.add_subcommand("contours", "Draw the silhouettes and suggestive contours of a mesh from the view sphere");
    cmd->add_option("mesh", o->mesh, "OFF or OBJ file, or builtin:sphere|torus|vase")->required();
    cmd->add_option("--out", o->out, "output folder (created if missing)")->required();
    cmd->add_option("--views", o->views, "number of view-sphere directions")->capture_default_str();
    cmd->add_option("--view", o->view, "draw only this view index");
    cmd->add_option("--size", o->params.image_size, "image size in pixels")->capture_default_str();
    cmd->add_option("--line-width", o->params.line_width_px, "line width in pixels")->capture_default_str();
    cmd->add_option("--sc-threshold", o->params.sc_threshold,
                    "suggestive contour D_w kr threshold (x rtsc feature size^-2)")
        ->capture_default_str();
    cmd->add_option("--sc-fade", o->params.sc_fade, "drop weak suggestive contours as rtsc's fading does (rtsc: 0.03)")
        ->capture_default_str();
    cmd->add_flag("!--no-suggestive", o->params.suggestive, "draw silhouettes and borders only");
    cmd->add_flag("!--no-boundaries", o->params.boundaries, "do not draw open mesh borders");
    cmd->add_option("--sheet-tile", o->sheet_tile, "contact sheet tile size in pixels")->capture_default_str();
    cmd->add_option("--backend", o->backend, "vulkan, cpu, or auto (the faster one for the device: cpu on lavapipe)")
        ->capture_default_str();
    cmd->add_flag("--allow-degenerate", o->allow_degenerate, "drop degenerate faces with a warning instead of failing");
    cmd->callback([o, &global, &action] { action = [o, &global] { return run(*o, global); }; });
}

}  // namespace s2d::cli
