#include "engine/assembly/assemble.h"

#include <chrono>
#include <limits>

#include "engine/assembly/placement.h"
#include "engine/assembly/snapping.h"

namespace s2d::assembly {
namespace {

using Clock = std::chrono::steady_clock;
double ms_since(Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); }

std::vector<glm::vec3> transformed_points(const std::vector<glm::vec3>& points, const PartTransform& t) {
    std::vector<glm::vec3> out;
    out.reserve(points.size());
    for (const glm::vec3& p : points) out.push_back(t.apply(p));
    return out;
}

}  // namespace

std::vector<PlacedNeighbour> placed_neighbours(const Design& design, const database::Model& source, int part) {
    std::vector<PlacedNeighbour> out;
    std::vector<bool> usable(design.parts.size(), true);
    for (const database::Contact& c : source.contacts) {
        if (c.a != part && c.b != part) continue;
        int q = c.a == part ? c.b : c.a;
        if (std::optional<size_t> d = counterpart_in_design(design, source, q, usable)) out.push_back({*d, &c});
    }
    return out;
}

std::vector<size_t> add_part(Design& design, const std::vector<database::Model>& models, SourcePart part,
                             const CanvasView& canvas, const std::optional<Rect>& sketch,
                             const AssemblyParams& params) {
    const database::Model& m = models.at(part.model);
    const database::Part& source = m.parts.at(part.part);
    PlacedPart placed;
    placed.source = part;
    placed.label = source.label;

    auto t0 = Clock::now();
    PartTransform fit = sketch ? fit_to_sketch(source.mesh, canvas, *sketch) : PartTransform{};
    placed.report.fit_ms = ms_since(t0);

    t0 = Clock::now();
    PartTransform transform = place_part(models, design, part, fit);
    placed.report.placement_ms = ms_since(t0);

    const std::vector<PlacedNeighbour> neighbours = placed_neighbours(design, m, int(part.part));
    t0 = Clock::now();
    if (params.stitching) {
        // Keep smooth joins smooth, against the first neighbour that had one in the source.
        for (const PlacedNeighbour& n : neighbours) {
            const database::Part& q = m.parts[size_t(n.contact->a == int(part.part) ? n.contact->b : n.contact->a)];
            float r = params.stitch.connector_radius;
            Connector sp = connector(source.mesh, n.contact->points, r), sq = connector(q.mesh, n.contact->points, r);
            std::vector<glm::vec3> here = transformed_points(n.contact->points, transform);
            geometry::Mesh moved = transformed(source.mesh, transform);
            Connector pp = connector(moved, here, r), pq = connector(design.parts[n.design_part].mesh, here, r);
            glm::bvec3 axes(false);
            PartTransform s = smoothness_scaling(sp, sq, pp, pq, params.stitch, &axes);
            if (glm::any(axes)) {
                transform = transform.then(s);
                placed.report.smooth_scaled = true;
                break;
            }
        }
    }
    placed.report.stitching_ms = ms_since(t0);
    placed.transform = transform;
    placed.mesh = transformed(source.mesh, transform);

    t0 = Clock::now();
    if (params.snapping) {
        std::vector<SnapTarget> targets;
        std::vector<size_t> target_part;
        for (const PlacedNeighbour& n : neighbours)
            for (const glm::vec3& p : n.contact->points) {
                glm::vec3 here = transform.apply(p);
                targets.push_back({here, closest_point_on_mesh(design.parts[n.design_part].mesh, here)});
                target_part.push_back(n.design_part);
            }
        SnapResult snap = snap_by_shape_matching(placed.mesh, targets, params.snap);
        placed.report.contacts_snapped = int(targets.size());
        placed.report.rigidity_error = snap.rigidity_error;
        placed.report.edge_strain = snap.edge_strain;
        placed.report.inverted_faces = snap.inverted_faces;
        for (size_t i = 0; i < targets.size(); ++i) {
            glm::vec3 on = closest_point_on_mesh(design.parts[target_part[i]].mesh, snap.moved_points[i]);
            placed.report.max_contact_distance =
                std::max(placed.report.max_contact_distance, glm::distance(on, snap.moved_points[i]));
        }
    }
    placed.report.snapping_ms = ms_since(t0);

    t0 = Clock::now();
    if (params.stitching)
        for (const PlacedNeighbour& n : neighbours)
            placed.report.seam_vertices +=
                sew_open_borders(placed.mesh, design.parts[n.design_part].mesh, params.stitch.seam_distance);
    placed.report.stitching_ms += ms_since(t0);

    std::vector<size_t> added{design.parts.size()};
    design.parts.push_back(std::move(placed));
    if (params.mirror_counterparts && source.counterpart >= 0) {
        geometry::Plane plane = design_plane(design, models);
        PlacedPart mirror = mirrored_counterpart(design.parts[added[0]], int(added[0]), m, plane);
        added.push_back(design.parts.size());
        design.parts.push_back(std::move(mirror));
    }
    return added;
}

float gap_to_design(const Design& design, size_t index) {
    glm::vec3 lo(std::numeric_limits<float>::max()), hi(-std::numeric_limits<float>::max());
    for (const PlacedPart& p : design.parts)
        for (const glm::vec3& v : p.mesh.positions) lo = glm::min(lo, v), hi = glm::max(hi, v);
    const float diagonal = glm::length(hi - lo);
    if (!(diagonal > 0.0f)) return 1.0f;
    float gap = diagonal;
    for (size_t j = 0; j < design.parts.size(); ++j)
        if (j != index) gap = std::min(gap, mesh_gap(design.parts.at(index).mesh, design.parts[j].mesh, gap));
    return gap / diagonal;
}

void remove_part(Design& design, size_t index) {
    if (index >= design.parts.size()) return;
    std::vector<int> new_index(design.parts.size(), -1);
    std::vector<PlacedPart> kept;
    for (size_t i = 0; i < design.parts.size(); ++i) {
        const PlacedPart& p = design.parts[i];
        if (i == index || (p.mirror_of == int(index))) continue;
        new_index[i] = int(kept.size());
        kept.push_back(p);
    }
    for (PlacedPart& p : kept)
        if (p.mirror_of >= 0) p.mirror_of = new_index[size_t(p.mirror_of)];
    design.parts = std::move(kept);
}

}  // namespace s2d::assembly
