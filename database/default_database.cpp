#include "database/default_database.h"

#include "database/build.h"

namespace s2d::database {

Model analyse_generated(const GeneratedModel& g, const AnalysisParams& analysis) {
    geometry::Mesh mesh;
    std::vector<std::string> labels;
    for (const geometry::NamedMesh& piece : g.pieces) {
        geometry::append(mesh, piece.mesh);
        labels.resize(mesh.faces.size(), label_of_node(piece.name));
    }
    // Generated models are built in the model frame already.
    float scale = normalize_into_frame(mesh, glm::mat3(1.0f));
    Model m = cut_into_parts(mesh, labels, g.object_class, g.name, "s2d generator", analysis);
    m.scale = scale;
    return m;
}

GeneratedCollection analyse_generated_collection(const GeneratorParams& generator, const AnalysisParams& analysis,
                                                 const Progress& progress, const std::vector<size_t>* places) {
    std::vector<GeneratedModel> all = generate_collection(generator);
    std::vector<GeneratedModel> models;
    if (places)
        for (size_t i : *places) models.push_back(std::move(all.at(i)));
    else
        models = std::move(all);
    GeneratedCollection out;
    out.models.resize(models.size());
    size_t done = 0;
#pragma omp parallel for schedule(dynamic)
    for (int i = 0; i < int(models.size()); ++i) {
        out.models[size_t(i)] = analyse_generated(models[size_t(i)], analysis);
#pragma omp critical
        {
            ++done;
            if (progress) progress(done, models.size());
        }
    }
    for (const GeneratedModel& g : models) out.styles[g.name] = g.style;
    return out;
}

Database build_default_database(const GeneratorParams& generator, const AnalysisParams& analysis,
                                const Progress& progress) {
    BuildRequest request;
    request.sources.push_back({.generator = generator});
    request.analysis = analysis;
    request.views.views = 0;
    return build_database(request, {}, [&](const std::string&, size_t done, size_t total) {
        if (progress) progress(done, total);
    });
}

}  // namespace s2d::database
