#include "engine/geometry/mesh_io.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string_view>

#include "engine/io/atomic_file.h"

namespace s2d::geometry {

MeshError::MeshError(const std::string& file, size_t line, const std::string& what)
    : std::runtime_error(line ? file + ":" + std::to_string(line) + ": " + what : file + ": " + what),
      file_(file),
      line_(line) {}

namespace {

// Meshes of a few million triangles are real; a file past this is refused before it is read.
constexpr std::uintmax_t kMostMeshBytes = std::uintmax_t(256) << 20;

std::string read_whole(const std::filesystem::path& path) {
    std::error_code ec;
    const std::uintmax_t bytes = std::filesystem::file_size(path, ec);
    if (!ec && bytes > kMostMeshBytes)
        throw MeshError(path.string(), 0,
                        std::to_string(bytes) + " bytes, more than s2d reads from a mesh file (256 MiB)");
    std::ifstream in(path, std::ios::binary);
    if (!in) throw MeshError(path.string(), 0, "cannot open file");
    std::ostringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

// Splits text into whitespace-separated tokens, remembering each token's line; '#' starts a
// comment that runs to the end of the line.
struct Token {
    std::string_view text;
    size_t line;
};

std::vector<Token> tokenize(std::string_view text) {
    std::vector<Token> tokens;
    size_t line = 1;
    size_t i = 0;
    while (i < text.size()) {
        char c = text[i];
        if (c == '\n') {
            ++line;
            ++i;
        } else if (c == '#') {
            while (i < text.size() && text[i] != '\n') ++i;
        } else if (std::isspace(static_cast<unsigned char>(c))) {
            ++i;
        } else {
            size_t start = i;
            while (i < text.size() && !std::isspace(static_cast<unsigned char>(text[i])) && text[i] != '#') ++i;
            tokens.push_back({text.substr(start, i - start), line});
        }
    }
    return tokens;
}

float parse_float(const std::string& file, const Token& t, const char* what) {
    float value = 0.0f;
    const char* begin = t.text.data();
    const char* end = begin + t.text.size();
    if (*begin == '+') ++begin;  // from_chars rejects a leading '+'
    auto [ptr, ec] = std::from_chars(begin, end, value);
    if (ec == std::errc::result_out_of_range)
        throw MeshError(file, t.line, std::string(what) + " '" + std::string(t.text) + "' is out of range");
    if (ec != std::errc() || ptr != end)
        throw MeshError(file, t.line,
                        std::string("expected a number for ") + what + ", found '" + std::string(t.text) + "'");
    if (!std::isfinite(value))
        throw MeshError(file, t.line, std::string(what) + " is not finite ('" + std::string(t.text) + "')");
    return value;
}

long long parse_int(const std::string& file, const Token& t, const char* what) {
    long long value = 0;
    const char* begin = t.text.data();
    const char* end = begin + t.text.size();
    if (*begin == '+') ++begin;
    auto [ptr, ec] = std::from_chars(begin, end, value);
    if (ec != std::errc() || ptr != end)
        throw MeshError(file, t.line,
                        std::string("expected an integer for ") + what + ", found '" + std::string(t.text) + "'");
    return value;
}

// Adds polygon `poly` as a fan of triangles, dropping or rejecting degenerate ones.
void add_polygon(Mesh& mesh, const std::vector<uint32_t>& poly, size_t line, const std::string& file,
                 const MeshReadOptions& options, MeshReadReport* report, uint32_t group) {
    for (size_t i = 1; i + 1 < poly.size(); ++i) {
        glm::uvec3 f(poly[0], poly[i], poly[i + 1]);
        std::string problem;
        if (f.x == f.y || f.y == f.z || f.x == f.z) {
            problem = "degenerate face: vertex " + std::to_string(f.x == f.y || f.x == f.z ? f.x : f.y) + " repeats";
        } else {
            glm::dvec3 a = mesh.positions[f.x], b = mesh.positions[f.y], c = mesh.positions[f.z];
            if (glm::length(glm::cross(b - a, c - a)) == 0.0) problem = "degenerate face: zero area";
        }
        if (!problem.empty()) {
            if (!options.allow_degenerate) throw MeshError(file, line, problem);
            if (report) report->warnings.push_back(file + ":" + std::to_string(line) + ": " + problem + " (dropped)");
            continue;
        }
        mesh.faces.push_back(f);
        if (!mesh.group_names.empty()) mesh.face_groups.push_back(group);
    }
}

void check_result(const Mesh& mesh, const std::string& file) {
    if (mesh.faces.empty()) throw MeshError(file, 0, "mesh has no faces");
    if (surface_area(mesh) <= 0.0) throw MeshError(file, 0, "mesh has zero area");
}

}  // namespace

Mesh read_off(const std::filesystem::path& path, const MeshReadOptions& options, MeshReadReport* report) {
    const std::string file = path.string();
    std::string text = read_whole(path);
    std::vector<Token> tokens = tokenize(text);
    if (tokens.empty()) throw MeshError(file, 0, "file is empty");
    size_t at = 0;
    auto next = [&](const char* what) -> const Token& {
        if (at >= tokens.size())
            throw MeshError(file, tokens.back().line, std::string("file ends where ") + what + " was expected");
        return tokens[at++];
    };
    const Token& header = next("the OFF header");
    if (header.text != "OFF")
        throw MeshError(file, header.line, "expected 'OFF' header, found '" + std::string(header.text) + "'");
    long long nv = parse_int(file, next("the vertex count"), "the vertex count");
    const Token& nf_token = next("the face count");
    long long nf = parse_int(file, nf_token, "the face count");
    parse_int(file, next("the edge count"), "the edge count");
    if (nv <= 0) throw MeshError(file, header.line, "vertex count must be positive, is " + std::to_string(nv));
    if (nf <= 0) throw MeshError(file, nf_token.line, "face count must be positive, is " + std::to_string(nf));
    // Each vertex takes 3 tokens and each face at least 1: counts beyond that cannot be true,
    // and checking first keeps a lying header from making us allocate gigabytes.
    if (size_t(nv) * 3 + size_t(nf) > tokens.size() - at)
        throw MeshError(file, nf_token.line,
                        "header promises " + std::to_string(nv) + " vertices and " + std::to_string(nf) +
                            " faces, but the file is too short for them");

    Mesh mesh;
    mesh.positions.resize(size_t(nv));
    for (long long i = 0; i < nv; ++i) {
        glm::vec3 p;
        for (int c = 0; c < 3; ++c) p[c] = parse_float(file, next("a vertex coordinate"), "a vertex coordinate");
        mesh.positions[size_t(i)] = p;
    }
    std::vector<uint32_t> poly;
    for (long long i = 0; i < nf; ++i) {
        const Token& count_token = next("a face");
        long long n = parse_int(file, count_token, "the face's vertex count");
        if (n < 3)
            throw MeshError(file, count_token.line, "a face needs at least 3 vertices, has " + std::to_string(n));
        poly.clear();
        for (long long k = 0; k < n; ++k) {
            if (at >= tokens.size() || tokens[at].line != count_token.line)
                throw MeshError(file, count_token.line,
                                "face has " + std::to_string(k) + " of its " + std::to_string(n) + " vertex indices");
            const Token& t = tokens[at++];
            long long v = parse_int(file, t, "a vertex index");
            if (v < 0) throw MeshError(file, t.line, "negative vertex index " + std::to_string(v));
            if (v >= nv)
                throw MeshError(file, t.line,
                                "vertex index " + std::to_string(v) + " out of range (mesh has " + std::to_string(nv) +
                                    " vertices)");
            poly.push_back(uint32_t(v));
        }
        // Optional per-face colour on the same line.
        while (at < tokens.size() && tokens[at].line == count_token.line) ++at;
        if (report) ++report->polygons;
        add_polygon(mesh, poly, count_token.line, file, options, report, 0);
    }
    check_result(mesh, file);
    return mesh;
}

Mesh read_obj(const std::filesystem::path& path, const MeshReadOptions& options, MeshReadReport* report) {
    const std::string file = path.string();
    std::string text = read_whole(path);
    Mesh mesh;
    uint32_t group = 0;
    std::vector<uint32_t> poly;
    std::istringstream in(text);
    std::string line_text;
    size_t line = 0;
    bool any = false;
    while (std::getline(in, line_text)) {
        ++line;
        std::vector<Token> tokens = tokenize(line_text);
        if (tokens.empty()) continue;
        any = true;
        for (Token& t : tokens) t.line = line;
        std::string_view kind = tokens[0].text;
        if (kind == "v") {
            if (tokens.size() < 4) throw MeshError(file, line, "a vertex needs 3 coordinates");
            glm::vec3 p;
            for (int c = 0; c < 3; ++c) p[c] = parse_float(file, tokens[size_t(c) + 1], "a vertex coordinate");
            mesh.positions.push_back(p);
        } else if (kind == "f") {
            if (tokens.size() < 4) throw MeshError(file, line, "a face needs at least 3 vertices");
            poly.clear();
            for (size_t k = 1; k < tokens.size(); ++k) {
                Token index_token = tokens[k];
                index_token.text = index_token.text.substr(0, index_token.text.find('/'));
                long long v = parse_int(file, index_token, "a vertex index");
                long long count = (long long)mesh.positions.size();
                if (v == 0) throw MeshError(file, line, "vertex index 0 (OBJ indices start at 1)");
                long long resolved = v > 0 ? v - 1 : count + v;  // negative: relative to the last vertex
                if (resolved < 0 || resolved >= count)
                    throw MeshError(file, line,
                                    "vertex index " + std::to_string(v) + " out of range (" + std::to_string(count) +
                                        " vertices so far)");
                poly.push_back(uint32_t(resolved));
            }
            if (mesh.group_names.empty()) mesh.group_names.push_back("default");
            if (report) ++report->polygons;
            add_polygon(mesh, poly, line, file, options, report, group);
        } else if (kind == "g" || kind == "o") {
            std::string name = tokens.size() > 1 ? std::string(tokens[1].text) : "default";
            auto it = std::find(mesh.group_names.begin(), mesh.group_names.end(), name);
            group = uint32_t(it - mesh.group_names.begin());
            if (it == mesh.group_names.end()) mesh.group_names.push_back(name);
        }
        // vt, vn, usemtl, mtllib, s, l, p: not needed by s2d.
    }
    if (!any) throw MeshError(file, 0, "file is empty");
    if (mesh.positions.empty()) throw MeshError(file, 0, "no vertices ('v' lines)");
    check_result(mesh, file);
    // One group named "default" carries no information.
    if (mesh.group_names.size() == 1 && mesh.group_names[0] == "default") {
        mesh.group_names.clear();
        mesh.face_groups.clear();
    }
    return mesh;
}

Mesh read_mesh(const std::filesystem::path& path, const MeshReadOptions& options, MeshReadReport* report) {
    std::string ext = path.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    if (ext == ".off") return read_off(path, options, report);
    if (ext == ".obj") return read_obj(path, options, report);
    throw MeshError(path.string(), 0, "unknown mesh format '" + ext + "' (s2d reads .off and .obj)");
}

void write_obj(const std::filesystem::path& path, const Mesh& mesh) {
    // Coordinates in their shortest form that reads back to the same float, so an exported
    // design re-imports exactly; the file is written whole or not at all.
    std::string text = "# written by s2d\n";
    auto number = [&](float v) {
        char buf[32];
        const auto r = std::to_chars(buf, buf + sizeof buf, v);
        text.append(buf, r.ptr);
    };
    for (const glm::vec3& p : mesh.positions) {
        text += "v ";
        number(p.x);
        text += ' ';
        number(p.y);
        text += ' ';
        number(p.z);
        text += '\n';
    }
    uint32_t current = UINT32_MAX;
    for (size_t i = 0; i < mesh.faces.size(); ++i) {
        if (!mesh.face_groups.empty() && mesh.face_groups[i] != current) {
            current = mesh.face_groups[i];
            text += "g " + mesh.group_names[current] + '\n';
        }
        const glm::uvec3& f = mesh.faces[i];
        text += "f " + std::to_string(f.x + 1) + ' ' + std::to_string(f.y + 1) + ' ' + std::to_string(f.z + 1) + '\n';
    }
    io::write_file_atomically(path, text);
}

}  // namespace s2d::geometry
