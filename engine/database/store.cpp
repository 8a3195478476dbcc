#include "engine/database/store.h"

#include <cstdio>
#include <iomanip>
#include <map>
#include <sstream>

#include "engine/io/atomic_file.h"
#include "engine/io/byte_stream.h"
#include "engine/io/json_file.h"
#include "engine/io/section_file.h"

namespace s2d::database {
namespace {

constexpr char kMagic[4] = {'S', '2', 'D', 'B'};

void put_mesh(io::ByteWriter& w, const geometry::Mesh& m) {
    w.array(m.positions);
    w.array(m.faces);
}

geometry::Mesh get_mesh(io::ByteReader& r) {
    geometry::Mesh m;
    m.positions = r.array<glm::vec3>("mesh positions");
    m.faces = r.array<glm::uvec3>("mesh faces");
    for (const glm::uvec3& f : m.faces)
        if (f.x >= m.positions.size() || f.y >= m.positions.size() || f.z >= m.positions.size())
            r.fail("mesh faces", "vertex index out of range");
    return m;
}

}  // namespace

std::vector<uint8_t> encode_models(const std::vector<Model>& models) {
    io::ByteWriter w;
    w.u32(uint32_t(models.size()));
    for (const Model& m : models) {
        w.string(m.name);
        w.string(m.source);
        w.u32(uint32_t(m.object_class));
        w.pod(m.orientation);
        w.f32(m.scale);
        w.vec3(m.symmetry.plane.normal);
        w.f32(m.symmetry.plane.offset);
        w.f32(m.symmetry.error);
        w.u32(m.symmetry.found);
        w.u32(uint32_t(m.parts.size()));
        for (const Part& p : m.parts) {
            w.string(p.label);
            put_mesh(w, p.mesh);
            w.u32(uint32_t(p.pieces.size()));
            for (const Piece& piece : p.pieces) w.array(piece.faces);
            w.vec3(p.obb.center);
            w.pod(p.obb.axes);
            w.vec3(p.obb.half_extent);
            w.pod(int32_t(p.counterpart));
            w.u32(p.self_symmetric);
            w.array(p.source_faces);
            w.array(p.d2);
        }
        w.u32(uint32_t(m.contacts.size()));
        for (const Contact& c : m.contacts) {
            w.pod(int32_t(c.a));
            w.pod(int32_t(c.b));
            w.array(c.points);
        }
    }
    return w.bytes();
}

std::vector<Model> decode_models(const std::vector<uint8_t>& bytes, const std::string& origin) {
    io::ByteReader r(bytes, origin + ", section models");
    uint32_t count = r.u32("model count");
    std::vector<Model> models;
    for (uint32_t i = 0; i < count; ++i) {
        Model m;
        m.name = r.string("model name");
        m.source = r.string("model source");
        uint32_t c = r.u32("model class");
        if (c > uint32_t(ObjectClass::Lamp)) r.fail("model class", "unknown class " + std::to_string(c));
        m.object_class = ObjectClass(c);
        m.orientation = r.pod<glm::mat3>("orientation");
        m.scale = r.f32("scale");
        m.symmetry.plane.normal = r.vec3("symmetry normal");
        m.symmetry.plane.offset = r.f32("symmetry offset");
        m.symmetry.error = r.f32("symmetry error");
        m.symmetry.found = r.u32("symmetry found") != 0;
        uint32_t parts = r.u32("part count");
        for (uint32_t k = 0; k < parts; ++k) {
            Part p;
            p.label = r.string("part label");
            p.mesh = get_mesh(r);
            uint32_t pieces = r.u32("piece count");
            for (uint32_t q = 0; q < pieces; ++q) p.pieces.push_back({r.array<uint32_t>("piece faces")});
            p.obb.center = r.vec3("obb centre");
            p.obb.axes = r.pod<glm::mat3>("obb axes");
            p.obb.half_extent = r.vec3("obb extent");
            p.counterpart = r.pod<int32_t>("counterpart");
            p.self_symmetric = r.u32("self symmetric") != 0;
            p.source_faces = r.array<uint32_t>("source faces");
            p.d2 = r.array<float>("d2 distribution");
            m.parts.push_back(std::move(p));
        }
        uint32_t contacts = r.u32("contact count");
        for (uint32_t k = 0; k < contacts; ++k) {
            Contact ct;
            ct.a = r.pod<int32_t>("contact part");
            ct.b = r.pod<int32_t>("contact part");
            if (ct.a < 0 || ct.b < 0 || size_t(ct.a) >= m.parts.size() || size_t(ct.b) >= m.parts.size())
                r.fail("contact part", "part index out of range");
            ct.points = r.array<glm::vec3>("contact points");
            m.contacts.push_back(std::move(ct));
        }
        for (const Part& p : m.parts)
            if (p.counterpart >= int(m.parts.size())) r.fail("counterpart", "part index out of range");
        models.push_back(std::move(m));
    }
    if (!r.at_end()) r.fail("end of section", "unexpected trailing bytes");
    return models;
}

void write_database(const std::filesystem::path& path, const Database& db) {
    io::SectionFile file;
    std::string meta = meta_to_json(db.meta).dump(2);
    file.set("meta", std::vector<uint8_t>(meta.begin(), meta.end()));
    file.set("models", encode_models(db.models));
    if (db.views) {
        // Only a complete database goes to a file: one still building lives in memory.
        for (size_t m = 0; m < db.models.size(); ++m)
            for (size_t p = 0; p < db.models[m].parts.size(); ++p)
                if (!has_words(*db.views, m, p))
                    throw std::invalid_argument(path.string() + ": part " + std::to_string(p) + " of " +
                                                db.models[m].name +
                                                " has no words yet; only a finished database is written");
        file.set("views", encode_view_data(*db.views));
    }
    if (!db.light_fields.empty()) {
        if (db.light_fields.size() != db.models.size())
            throw std::invalid_argument(path.string() + ": light fields do not match the models");
        io::ByteWriter w;
        w.u32(uint32_t(db.light_fields.size()));
        for (const std::vector<float>& f : db.light_fields) w.array(f);
        file.set("light_fields", w.bytes());
    }
    file.write(path, kMagic, kDatabaseFormatVersion);
}

Database read_database(const std::filesystem::path& path) {
    uint32_t version = 0;
    io::SectionFile file = io::SectionFile::read(path, kMagic, kDatabaseFormatVersion, &version);
    if (version < kDatabaseFormatVersion)
        throw io::FileError(path.string() + ": format version " + std::to_string(version) +
                            " was written by an older s2d (this one reads " + std::to_string(kDatabaseFormatVersion) +
                            ", which stores every drawing parameter); build it again from its "
                            "sources with `s2d build SOURCES --out " +
                            path.string() + "`, or `s2d default-database --rebuild` for the default database");
    Database db;
    const std::vector<uint8_t>& meta = file.get("meta");
    const nlohmann::json meta_json = io::parse_json(
        std::string_view(reinterpret_cast<const char*>(meta.data()), meta.size()), path.string() + ": section meta");
    db.meta = meta_from_json(meta_json, path.string());
    db.models = decode_models(file.get("models"), path.string());
    if (db.meta.shard && db.meta.shard->places.size() != db.models.size())
        throw io::FileError(path.string() +
                            ": section meta, shard.places: " + std::to_string(db.meta.shard->places.size()) +
                            " places for " + std::to_string(db.models.size()) + " models");
    if (file.has("light_fields")) {
        const std::vector<uint8_t>& bytes = file.get("light_fields");
        io::ByteReader r(bytes, path.string() + ": section light_fields");
        const uint32_t count = r.u32("models");
        if (count != db.models.size())
            throw io::FileError(path.string() + ": section light_fields does not match the models");
        db.light_fields.resize(count);
        for (std::vector<float>& f : db.light_fields) f = r.array<float>("light field");
    }
    if (file.has("views")) {
        db.views = decode_view_data(file.get("views"), path.string());
        db.views_checksum = io::checksum(file.get("views"));
        if (db.views->words.size() != db.models.size())
            throw io::FileError(path.string() + ": section views does not match the models");
        for (size_t m = 0; m < db.models.size(); ++m)
            if (db.views->words[m].size() != db.models[m].parts.size())
                throw io::FileError(path.string() + ": section views does not match the parts of " + db.models[m].name);
    }
    return db;
}

namespace {

// "  build: import and analysis 12.9 s (1.9 cores); ...": the stages in the order they run,
// each with the cores it kept busy where its CPU time was recorded, then any other stage.
std::string describe_stages(const std::map<std::string, double>& stages) {
    static const std::vector<std::pair<std::string, std::string>> known = {
        {"import_and_analysis", "import and analysis"},
        {"light_fields", "light fields"},
        {"vocabulary_drawings", "drawings for the vocabularies"},
        {"vocabulary_training", "k-means"},
        {"words", "every part's words"},
        {"views", "all drawing and describing"},
    };
    std::ostringstream out;
    out << std::fixed << std::setprecision(1) << "  build:";
    auto one = [&](const std::string& key, const std::string& name) {
        out << " " << name << " " << stages.at(key) << " s";
        auto cpu = stages.find(key + "_cpu");
        if (cpu != stages.end() && stages.at(key) > 0.0) out << " (" << cpu->second / stages.at(key) << " cores)";
        out << ";";
    };
    for (const auto& [key, name] : known)
        if (stages.count(key)) one(key, name);
    for (const auto& [key, seconds] : stages) {
        bool listed = key.ends_with("_cpu");
        for (const auto& k : known) listed = listed || k.first == key;
        if (!listed) one(key, key);
    }
    out << "\n";
    return out.str();
}

}  // namespace

std::string describe(const Database& db, const std::filesystem::path& path) {
    std::ostringstream out;
    std::error_code ec;
    auto bytes = std::filesystem::file_size(path, ec);
    out << path.string() << ": " << (ec ? 0 : bytes) << " bytes, " << db.models.size() << " models\n";
    std::map<ObjectClass, std::map<std::string, int>> parts;
    std::map<ObjectClass, int> models;
    for (const Model& m : db.models) {
        ++models[m.object_class];
        for (const Part& p : m.parts) ++parts[m.object_class][p.label];
    }
    for (const auto& [c, n] : models) {
        out << "  " << class_name(c) << " (" << class_group_name(class_group(c)) << "): " << n << " models; parts:";
        for (const auto& [label, count] : parts[c]) out << " " << label << " " << count;
        out << "\n";
    }
    {
        // Every model's parts, pieces, analysis and order: with the matching data's checksum,
        // what a merged sharded build and the one-machine build are compared by.
        char print[32];
        std::snprintf(print, sizeof print, "%016llx", (unsigned long long)io::checksum(encode_models(db.models)));
        out << "  models: XXH3 " << print << "\n";
    }
    if (db.meta.shard)
        out << "  shard " << db.meta.shard->index << " of " << db.meta.shard->count << " (vocabularies "
            << db.meta.shard->vocabularies << ", collection " << db.meta.shard->collection << ")\n";
    else if (!db.meta.vocabularies.empty())
        out << "  described with the vocabulary set " << db.meta.vocabularies << "\n";
    if (!db.meta.representatives.empty()) {
        out << "  representatives (light-field centres):";
        for (const auto& [c, name] : db.meta.representatives) out << " " << class_name(c) << " " << name;
        out << "\n";
    }
    if (db.views) {
        size_t drawings = 0, words = 0;
        for (const auto& model : db.views->words)
            for (const PartWords& p : model) {
                drawings += p.sketch.size() + 4;
                for (const Words& w : p.sketch) words += w.size();
            }
        out << "  views: " << db.views->params.views << " per part + 2 common views; " << drawings << " drawings of "
            << db.views->params.describe.normalize.size << "x" << db.views->params.describe.normalize.size << ", "
            << words << " sketch-term words\n";
        out << "  vocabularies: sketch " << db.views->vocabularies[0].size() << ", detail "
            << db.views->vocabularies[1].size() << ", style " << db.views->vocabularies[2].size()
            << " words; common views of " << db.views->common_view.size() << " labels\n";
        // The same collection and parameters give the same words and vocabularies on every
        // run and machine: this is what to compare (tests/cli/reproducible_build.cmake).
        char print[32];
        const uint64_t sum = db.views_checksum ? *db.views_checksum : io::checksum(encode_view_data(*db.views));
        std::snprintf(print, sizeof print, "%016llx", (unsigned long long)sum);
        out << "  matching data: XXH3 " << print << " (every parameter, vocabulary and word)\n";
    } else {
        out << "  views, features, vocabularies: not built (build with --views N to add them)\n";
    }
    if (db.views) {
        const ViewBuildParams& p = db.views->params;
        const features::DescribeParams& d = p.describe;
        out << "  drawing: rules v" << d.drawing_version << ", rendered at " << d.contours.image_size << " px, lines "
            << d.contours.line_width_px << " px, suggestive-contour threshold " << d.contours.sc_threshold << " (fade "
            << d.contours.sc_fade << "); Gabor f0 " << d.galf.peak_frequency << ", line width " << d.galf.line_width
            << ", bandwidth " << d.galf.bandwidth_ratio << "; GALF " << d.galf.grid << "x" << d.galf.grid
            << " keypoints, patch " << d.galf.feature_size << "; vocabularies from " << p.vocabulary_samples
            << " samples, " << p.kmeans_iterations << " k-means iterations, seed " << p.seed << "\n";
    }
    out << "  built by " << (db.meta.created_by.empty() ? "?" : db.meta.created_by) << " from";
    for (const SourceRecord& s : db.meta.sources)
        out << " " << (s.path.empty() ? s.kind : s.path + " (" + s.kind + ")") << " " << s.models << " models;";
    out << "\n";
    if (!db.meta.stage_seconds.empty()) out << describe_stages(db.meta.stage_seconds);
    if (db.meta.has_styles())
        out << "  styles: " << db.meta.styles.size() << " models (the generator's truth, for evaluation)\n";
    return out.str();
}

}  // namespace s2d::database
