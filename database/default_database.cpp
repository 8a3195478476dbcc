#include "database/default_database.h"

#include "database/light_field.h"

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

Database build_default_database(const GeneratorParams& generator, const AnalysisParams& analysis, const Progress& progress) {
    std::vector<GeneratedModel> models = generate_collection(generator);
    Database db;
    db.models.resize(models.size());
    size_t done = 0;
#pragma omp parallel for schedule(dynamic)
    for (int i = 0; i < int(models.size()); ++i) {
        db.models[size_t(i)] = analyse_generated(models[size_t(i)], analysis);
#pragma omp critical
        {
            ++done;
            if (progress) progress(done, models.size());
        }
    }
    nlohmann::json styles = nlohmann::json::object();
    for (const GeneratedModel& g : models) styles[g.name] = g.style;
    db.meta["format"] = "s2d-database";
    db.meta["sources"] = {{{"kind", "generator"}, {"seed", generator.seed}, {"count", generator.count}, {"coherence", generator.coherence}}};
    db.meta["styles"] = styles;  // the generator's truth, for evaluation
    db.meta["representatives"] = representatives_json(db.models);
    return db;
}

}  // namespace s2d::database
