#include "database/part_cutting.h"

#include <algorithm>
#include <map>

#include "engine/geometry/point_index.h"
#include "engine/geometry/sampling.h"
#include "engine/geometry/shape_distribution.h"
#include "engine/geometry/submesh.h"

namespace s2d::database {
namespace {

float diagonal_of(const geometry::Mesh& m) { return glm::length(geometry::bounds(m).extent()); }

// Up to `count` of `points`, spread out: farthest-point order from the first.
std::vector<glm::vec3> spread(const std::vector<glm::vec3>& points, int count) {
    std::vector<glm::vec3> out;
    if (points.empty()) return out;
    std::vector<float> d(points.size(), 1e30f);
    size_t next = 0;
    for (int k = 0; k < count && k < int(points.size()); ++k) {
        out.push_back(points[next]);
        size_t best = 0;
        for (size_t i = 0; i < points.size(); ++i) {
            d[i] = std::min(d[i], glm::distance(points[i], points[next]));
            if (d[i] > d[best]) best = i;
        }
        if (d[best] <= 0.0f) break;
        next = best;
    }
    return out;
}

struct Unit {
    std::string label;
    std::vector<uint32_t> faces;                // of the model mesh
    std::vector<std::vector<uint32_t>> pieces;  // of the model mesh
};

}  // namespace

bool is_paired_label(ObjectClass c, const std::string& label) {
    switch (c) {
        case ObjectClass::Chair: return label == "armrest";
        case ObjectClass::Airplane: return label == "wings" || label == "horizontal_tail" || label == "engines";
        case ObjectClass::Bird: return label == "wings";
        case ObjectClass::Vase: return label == "handle";
        default: return false;
    }
}

float normalize_into_frame(geometry::Mesh& mesh, const glm::mat3& rotation) {
    geometry::transform(mesh, rotation);
    geometry::Bounds b = geometry::bounds(mesh);
    float diagonal = glm::length(b.extent());
    float scale = diagonal > 0.0f ? 1.0f / diagonal : 1.0f;
    glm::vec3 centre = b.center();
    for (glm::vec3& p : mesh.positions) p = (p - centre) * scale;
    return scale;
}

Model cut_into_parts(const geometry::Mesh& mesh, const std::vector<std::string>& face_labels, ObjectClass c,
                     const std::string& name, const std::string& source, const AnalysisParams& params) {
    Model model;
    model.name = name;
    model.source = source;
    model.object_class = c;
    const float diagonal = diagonal_of(mesh);
    std::vector<glm::vec3> all = geometry::sample_surface(mesh, params.model_samples, params.seed);
    model.symmetry = geometry::detect_global_symmetry(all, params.symmetry_threshold);

    // Faces by label, in the class's label order, then any others.
    std::map<std::string, std::vector<uint32_t>> by_label;
    for (uint32_t f = 0; f < face_labels.size(); ++f) by_label[face_labels[f]].push_back(f);
    std::vector<std::string> order = class_labels(c);
    for (const auto& [label, faces] : by_label)
        if (std::find(order.begin(), order.end(), label) == order.end()) order.push_back(label);

    std::vector<Unit> units;
    std::vector<std::pair<size_t, size_t>> pairs;  // indices into units
    for (const std::string& label : order) {
        auto it = by_label.find(label);
        if (it == by_label.end()) continue;
        const std::vector<uint32_t>& faces = it->second;
        geometry::Mesh sub = geometry::extract_faces(mesh, faces);
        std::vector<std::vector<uint32_t>> pieces;
        for (const auto& comp : geometry::connected_components(sub)) {
            std::vector<uint32_t> model_faces;
            for (uint32_t f : comp) model_faces.push_back(faces[f]);
            pieces.push_back(std::move(model_faces));
        }
        // A paired label whose pieces fall on the two sides of the plane, mirroring each
        // other, becomes two units.
        bool split = false;
        if (is_paired_label(c, label) && model.symmetry.found && pieces.size() >= 2) {
            std::vector<std::vector<uint32_t>> side[2];
            for (auto& p : pieces) {
                glm::vec3 centroid(0.0f);
                for (uint32_t f : p) centroid += mesh.positions[mesh.faces[f].x];
                centroid /= float(p.size());
                float d = glm::dot(model.symmetry.plane.normal, centroid) - model.symmetry.plane.offset;
                side[d >= 0.0f ? 0 : 1].push_back(p);
            }
            if (!side[0].empty() && !side[1].empty()) {
                std::vector<uint32_t> fa, fb;
                for (auto& p : side[0]) fa.insert(fa.end(), p.begin(), p.end());
                for (auto& p : side[1]) fb.insert(fb.end(), p.begin(), p.end());
                std::vector<glm::vec3> sa = geometry::sample_surface(mesh, params.part_samples, params.seed + 1, fa);
                std::vector<glm::vec3> sb = geometry::sample_surface(mesh, params.part_samples, params.seed + 2, fb);
                geometry::PointIndex ib(sb);
                if (geometry::mirror_error(sa, ib, model.symmetry.plane) / diagonal < params.symmetry_threshold) {
                    split = true;
                    size_t first = units.size();
                    units.push_back({label, fa, side[0]});
                    units.push_back({label, fb, side[1]});
                    pairs.push_back({first, first + 1});
                }
            }
        }
        if (!split) units.push_back({label, faces, pieces});
    }

    std::vector<std::vector<glm::vec3>> samples;
    for (size_t u = 0; u < units.size(); ++u) {
        Part part;
        part.label = units[u].label;
        part.source_faces = units[u].faces;
        part.mesh = geometry::extract_faces(mesh, units[u].faces);
        std::map<uint32_t, uint32_t> local;  // model face -> part face
        for (uint32_t i = 0; i < units[u].faces.size(); ++i) local[units[u].faces[i]] = i;
        for (const auto& p : units[u].pieces) {
            Piece piece;
            for (uint32_t f : p) piece.faces.push_back(local[f]);
            part.pieces.push_back(std::move(piece));
        }
        samples.push_back(geometry::sample_surface(part.mesh, params.part_samples, params.seed + 10 + u));
        part.obb = geometry::fit_obb(samples.back());
        part.d2 = geometry::d2_distribution(part.mesh, {.pairs = params.d2_pairs, .seed = params.seed + u});
        if (model.symmetry.found) {
            geometry::PointIndex self(samples.back());
            part.self_symmetric = geometry::mirror_error(samples.back(), self, model.symmetry.plane) / diagonal <
                                  params.symmetry_threshold;
        }
        model.parts.push_back(std::move(part));
    }
    for (auto [a, b] : pairs) {
        model.parts[a].counterpart = int(b);
        model.parts[b].counterpart = int(a);
    }

    // Contacts: the surface points of one part within the contact distance of the other's.
    // Vertices join the samples: parts cut from one mesh share their border vertices exactly.
    const float reach = params.contact_distance * diagonal;
    for (size_t u = 0; u < samples.size(); ++u)
        samples[u].insert(samples[u].end(), model.parts[u].mesh.positions.begin(), model.parts[u].mesh.positions.end());
    std::vector<geometry::PointIndex> indexes;
    for (const auto& s : samples) indexes.emplace_back(s);
    for (size_t a = 0; a < model.parts.size(); ++a)
        for (size_t b = a + 1; b < model.parts.size(); ++b) {
            std::vector<glm::vec3> close;
            for (const glm::vec3& p : samples[a]) {
                float d2 = 0.0f;
                indexes[b].nearest(p, &d2);
                if (d2 <= reach * reach) close.push_back(p);
            }
            if (close.empty()) continue;
            model.contacts.push_back({int(a), int(b), spread(close, params.max_contact_points)});
        }
    return model;
}

}  // namespace s2d::database
