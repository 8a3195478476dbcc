#include "engine/assembly/placement.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace s2d::assembly {

InsertionRatios insertion_ratios(const Box& p, const Box& q) {
    InsertionRatios r;
    for (int i = 0; i < 3; ++i) {
        float p0 = p.lo[i], p1 = p.hi[i], q0 = q.lo[i], q1 = q.hi[i];
        float lp = p1 - p0, lq = q1 - q0;
        float eps = 1e-4f * std::max({lp, lq, 1e-6f});
        bool nested = (p0 >= q0 - eps && p1 <= q1 + eps) || (q0 >= p0 - eps && q1 <= p1 + eps);
        float cp = 0.5f * (p0 + p1), cq = 0.5f * (q0 + q1);
        if (nested) {
            r.relation[i] = AxisRelation::Centred;
            r.value[i] = lq > 1e-9f ? (cp - cq) / lq : 0.0f;
        } else if (cp >= cq) {
            r.relation[i] = AxisRelation::Above;
            r.value[i] = (q1 - p0) / std::max(lp, 1e-9f);
        } else {
            r.relation[i] = AxisRelation::Below;
            r.value[i] = (p1 - q0) / std::max(lp, 1e-9f);
        }
    }
    return r;
}

glm::vec3 place_centre(const InsertionRatios& ratios, glm::vec3 p_size, const Box& q) {
    glm::vec3 c;
    for (int i = 0; i < 3; ++i) {
        float lq = q.hi[i] - q.lo[i], lp = p_size[i];
        switch (ratios.relation[i]) {
            case AxisRelation::Centred: c[i] = 0.5f * (q.lo[i] + q.hi[i]) + ratios.value[i] * lq; break;
            case AxisRelation::Above: c[i] = q.hi[i] - ratios.value[i] * lp + 0.5f * lp; break;
            case AxisRelation::Below: c[i] = q.lo[i] + ratios.value[i] * lp - 0.5f * lp; break;
        }
    }
    return c;
}

std::optional<size_t> counterpart_in_design(const Design& design, const database::Model& source, int q,
                                            const std::vector<bool>& usable) {
    const database::Part& sq = source.parts[size_t(q)];
    glm::vec3 where = box_of(sq.mesh).centre();
    auto nearest = [&](bool exact) {
        std::optional<size_t> best;
        float best_d = std::numeric_limits<float>::max();
        for (size_t i = 0; i < design.parts.size(); ++i) {
            const std::string& label = design.parts[i].label;
            if (!usable[i] || (exact ? label != sq.label : !database::labels_compatible(sq.label, label))) continue;
            float d = glm::distance(box_of(design.parts[i].mesh).centre(), where);
            if (d < best_d) best_d = d, best = i;
        }
        return best;
    };
    std::optional<size_t> same = nearest(true);
    return same ? same : nearest(false);
}

geometry::Plane placed_plane(const database::Model& source, const PartTransform& t) {
    const geometry::Plane& sp = source.symmetry.plane;
    glm::vec3 on_plane = sp.normal * sp.offset;
    geometry::Plane p;
    // Normals map by the inverse transpose, which for an axis-aligned scale is 1/scale.
    p.normal = glm::normalize(sp.normal / t.scale);
    p.offset = glm::dot(p.normal, t.apply(on_plane));
    return p;
}

geometry::Plane design_plane(const Design& design, const std::vector<database::Model>& models) {
    for (const PlacedPart& p : design.parts) {
        if (p.mirror_of >= 0) continue;
        const database::Model& m = models[p.source.model];
        if (m.symmetry.found && m.parts[p.source.part].self_symmetric) return placed_plane(m, p.transform);
    }
    return {};
}

PartTransform place_part(const std::vector<database::Model>& models, const Design& design, SourcePart part,
                         const PartTransform& fit) {
    const database::Model& m = models[part.model];
    const database::Part& p = m.parts[part.part];
    const Box source_box = box_of(p.mesh);
    const Box fitted = transformed(source_box, fit);
    std::vector<bool> usable(design.parts.size(), true);

    // R1: each placed neighbour proposes a centre; together they decide by their mean.
    glm::vec3 sum(0.0f);
    int proposals = 0;
    std::vector<std::pair<int, size_t>> placed_neighbours;  // (source part, design part)
    for (int q : m.neighbours(int(part.part))) {
        std::optional<size_t> d = counterpart_in_design(design, m, q, usable);
        if (!d) continue;
        placed_neighbours.push_back({q, *d});
        InsertionRatios r = insertion_ratios(source_box, box_of(m.parts[size_t(q)].mesh));
        sum += place_centre(r, fitted.size(), box_of(design.parts[*d].mesh));
        ++proposals;
    }
    if (proposals == 0) return fit;
    PartTransform placed = fit.then(translation_by(sum / float(proposals) - fitted.centre()));

    // R2: self-symmetric neighbours share their mirror plane.
    if (p.self_symmetric && m.symmetry.found) {
        for (auto [q, d] : placed_neighbours) {
            const PlacedPart& other = design.parts[d];
            const database::Model& om = models[other.source.model];
            if (other.mirror_of >= 0 || !m.parts[size_t(q)].self_symmetric || !om.symmetry.found ||
                !om.parts[other.source.part].self_symmetric)
                continue;
            geometry::Plane target = placed_plane(om, other.transform);
            geometry::Plane own = placed_plane(m, placed);
            if (std::abs(glm::dot(target.normal, own.normal)) < 0.9f) continue;  // planes too different to align
            glm::vec3 c = transformed(source_box, placed).centre();
            glm::vec3 on_own = c - (glm::dot(own.normal, c) - own.offset) * own.normal;
            placed = placed.then(translation_by((target.offset - glm::dot(target.normal, on_own)) * target.normal));
            break;
        }
    }
    return placed;
}

PlacedPart mirrored_counterpart(const PlacedPart& placed, int placed_index, const database::Model& source,
                                const geometry::Plane& plane) {
    PlacedPart out;
    const database::Part& p = source.parts[placed.source.part];
    out.source = {placed.source.model, uint32_t(std::max(p.counterpart, 0))};
    out.label = placed.label;
    out.transform = placed.transform;
    out.mirror_of = placed_index;
    out.mesh = placed.mesh;
    for (glm::vec3& v : out.mesh.positions) v = plane.reflect(v);
    for (glm::uvec3& f : out.mesh.faces) std::swap(f.y, f.z);  // a reflection turns faces inside out
    return out;
}

}  // namespace s2d::assembly
