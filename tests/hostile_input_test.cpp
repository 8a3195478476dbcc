// Input made to hurt: files that announce sizes they do not have, or that are far
// larger or deeper than any real one. Each is refused with a message naming the file and what
// is wrong, and the reader's peak memory stays bounded: the process's high-water mark grows by
// less than 64 MiB over each case (a reader that believed the file would take gigabytes).
#include <sys/resource.h>

#include <cstring>
#include <fstream>
#include <functional>

#include <gtest/gtest.h>

#include "engine/database/store.h"
#include "engine/features/strokes.h"
#include "engine/geometry/gltf_io.h"
#include "engine/geometry/mesh_io.h"
#include "engine/image/png.h"
#include "engine/io/atomic_file.h"
#include "engine/io/json_file.h"
#include "engine/io/section_file.h"
#include "engine/session/script.h"
#include "database/orientation.h"

namespace s2d {
namespace {

std::filesystem::path dir() {
    static std::filesystem::path d = [] {
        std::filesystem::path p =
            std::filesystem::temp_directory_path() / ("s2d-hostile-" + std::to_string(::getpid()));
        std::filesystem::create_directories(p);
        return p;
    }();
    return d;
}

long peak_kb() {
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    return u.ru_maxrss;
}

// Runs `read`, which must throw a message containing each of `expected`; returns the growth of
// the peak resident size in MiB.
double refused(const std::function<void()>& read, const std::vector<std::string>& expected) {
    const long before = peak_kb();
    try {
        read();
        ADD_FAILURE() << "accepted";
    } catch (const std::exception& e) {
        for (const std::string& part : expected)
            EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
    }
    return double(peak_kb() - before) / 1024.0;
}

constexpr double kBoundMiB = 64.0;

TEST(HostileInput, AnOffHeaderAnnouncingABillionVertices) {
    const auto path = dir() / "billion.off";
    io::write_file_atomically(path, std::string("OFF\n1000000000 1000000000 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"));
    const double mib = refused([&] { geometry::read_off(path); }, {"billion.off", "1000000000 vertices"});
    EXPECT_LT(mib, kBoundMiB);
}

TEST(HostileInput, AHundredMegabyteStrokeFile) {
    const auto path = dir() / "huge-strokes.json";
    {
        std::ofstream out(path, std::ios::binary);
        out << R"({"format": "s2d-strokes", "version": 1, "strokes": [{"points": [)";
        const std::string point = "[100.0, 100.0], ";
        std::string chunk;
        for (int i = 0; i < 65536; ++i) chunk += point;
        for (size_t written = 0; written < (size_t(100) << 20); written += chunk.size()) out << chunk;
        out << "[1, 1]]}]}";
    }
    const double mib =
        refused([&] { features::read_sketch(path); }, {"huge-strokes.json", "bytes, more than s2d reads"});
    EXPECT_LT(mib, kBoundMiB);
}

TEST(HostileInput, JsonNestedAHundredThousandDeep) {
    // Valid JSON, but copying, comparing or destroying it recurses once a level (found by this
    // test: a stack overflow in read_script's copy of the steps), so the parse refuses it past
    // 64 levels. A design script whose steps are arrays within arrays:
    const auto path = dir() / "deep-script.json";
    const std::string deep = std::string(100000, '[') + std::string(100000, ']');
    io::write_file_atomically(path, R"({"format": "s2d-design-script", "version": 1, "steps": )" + deep + "}");
    const double mib = refused([&] { session::read_script(path); }, {"deep-script.json", "nested more than 64 deep"});
    EXPECT_LT(mib, kBoundMiB);
    // And a stroke file nested as deep.
    const auto strokes = dir() / "deep-strokes.json";
    io::write_file_atomically(strokes, R"({"format": "s2d-strokes", "version": 1, "strokes": )" + deep + "}");
    EXPECT_LT(refused([&] { features::read_sketch(strokes); }, {"deep-strokes.json", "nested more than 64 deep"}),
              kBoundMiB);
}

// PNG's chunk checksum (CRC-32, polynomial 0xedb88320).
uint32_t png_crc(const std::string& bytes) {
    uint32_t c = 0xffffffffu;
    for (unsigned char b : bytes) {
        c ^= b;
        for (int k = 0; k < 8; ++k) c = (c >> 1) ^ (0xedb88320u & (0u - (c & 1u)));
    }
    return c ^ 0xffffffffu;
}

// A PNG whose header says 60000 x 60000 (the decoder refuses it itself) and one at
// 20000 x 20000 (which the decoder alone would allocate: 400 MB), with a few bytes of pixels.
void write_png_header_only(const std::filesystem::path& path, uint32_t w, uint32_t h) {
    auto be32 = [](std::string& s, uint32_t v) {
        for (int k = 3; k >= 0; --k) s.push_back(char((v >> (8 * k)) & 0xff));
    };
    auto chunk = [&](std::string& out, const char* type, const std::string& data) {
        be32(out, uint32_t(data.size()));
        std::string body = std::string(type, 4) + data;
        out += body;
        be32(out, png_crc(body));
    };
    std::string ihdr;
    be32(ihdr, w);
    be32(ihdr, h);
    ihdr += std::string("\x08\x00\x00\x00\x00", 5);  // 8-bit greyscale
    std::string png = "\x89PNG\r\n\x1a\n";
    chunk(png, "IHDR", ihdr);
    chunk(png, "IDAT", std::string("\x78\x9c\x63\x00\x00\x00\x01\x00\x01", 9));
    chunk(png, "IEND", "");
    io::write_file_atomically(path, png);
}

TEST(HostileInput, APngOfSixtyThousandPixelsSquare) {
    for (uint32_t side : {60000u, 20000u}) {
        const auto path = dir() / ("huge-" + std::to_string(side) + ".png");
        write_png_header_only(path, side, side);
        std::vector<std::string> expected{path.filename().string(), "too large"};
        if (side == 20000) expected.push_back("20000 x 20000");
        const double mib = refused([&] { image::read_image(path, 1); }, expected);
        EXPECT_LT(mib, kBoundMiB) << side;
    }
}

// A real section file whose section table is rewritten (checksums made good again, as a
// crafted file would have them) to claim 64 GiB for a section.
TEST(HostileInput, ADatabaseWhoseSectionsClaimGigabytes) {
    const auto path = dir() / "claims.s2db";
    io::SectionFile file;
    file.set("models", std::vector<uint8_t>(4096, 7));
    file.write(path, "S2DB", 1);
    std::string bytes = io::read_file(path);
    // "S2DB" u32 version, u32 count, then the section: u32 name length, name, u64 offset,
    // u64 stored, u64 raw, u64 checksum; then the header's checksum.
    size_t at = 12;
    uint32_t name_length = 0;
    std::memcpy(&name_length, bytes.data() + at, 4);
    at += 4 + name_length;
    const size_t raw_at = at + 16, header_end = at + 32;
    const uint64_t claim = uint64_t(64) << 30;
    std::memcpy(bytes.data() + raw_at, &claim, 8);
    const uint64_t sum =
        io::checksum(std::span<const uint8_t>(reinterpret_cast<const uint8_t*>(bytes.data()), header_end));
    std::memcpy(bytes.data() + header_end, &sum, 8);
    io::write_file_atomically(path, bytes);
    const double mib =
        refused([&] { io::SectionFile::read(path, "S2DB", 1); }, {"claims.s2db", "section models", "68719476736"});
    EXPECT_LT(mib, kBoundMiB);
    // Through the database reader too, with its own message.
    EXPECT_LT(refused([&] { database::read_database(path); }, {"claims.s2db"}), kBoundMiB);
}

// What the fuzz targets found (tests/fuzz/regressions/), kept here too so the plain suite
// catches them without clang.
TEST(HostileInput, FoundByFuzzing_APngChunkClaimingAGigabyte) {
    // stb_image grew its buffer to the IDAT chunk's claimed length (1.19 GB for 70 bytes).
    const auto path = dir() / "idat-claims.png";
    io::write_file_atomically(path,
                              io::read_file(std::filesystem::path(S2D_SOURCE_DIR) /
                                            "tests/fuzz/regressions/fuzz_line_picture/idat-claims-a-gigabyte.png"));
    const double mib = refused([&] { image::read_image(path, 1); }, {"idat-claims.png", "damaged PNG", "claims"});
    EXPECT_LT(mib, kBoundMiB);
}

TEST(HostileInput, FoundByFuzzing_NumbersPastADouble) {
    // nlohmann's out_of_range escaped the readers without the file's name.
    const auto path = dir() / "overflow.json";
    io::write_file_atomically(
        path, std::string(R"({"format": "s2d-strokes", "version": 1, "strokes": [{"points": [[1e400, 1]]}]})"));
    refused([&] { features::read_sketch(path); }, {"overflow.json", "out of range"});
}

TEST(HostileInput, FoundByFuzzing_JsonOfTheWrongShape) {
    // A string where an object belongs: nlohmann's type_error escaped without the file's name.
    const auto path = dir() / "shape.json";
    io::write_file_atomically(path, std::string(R"("")"));
    refused([&] { database::read_orientation_overrides(path); }, {"shape.json", "expected an object"});
    io::write_file_atomically(path, std::string(R"({"format": 7, "version": 1, "strokes": []})"));
    refused([&] { features::read_sketch(path); }, {"shape.json"});
    io::write_file_atomically(path, std::string(R"({"format": ["s2d-design-script"], "steps": []})"));
    refused([&] { session::read_script(path); }, {"shape.json"});
}

TEST(HostileInput, FoundByFuzzing_GltfIndicesTheFileDoesNotHave) {
    // A glb whose accessor names a buffer view that is not there: vector::at's out_of_range
    // escaped without the file's name.
    const auto path = dir() / "missing-view.glb";
    io::write_file_atomically(path, io::read_file(std::filesystem::path(S2D_SOURCE_DIR) /
                                                  "tests/fuzz/regressions/fuzz_glb/buffer-view-missing.glb"));
    refused([&] { geometry::read_gltf(path); }, {"missing-view.glb", "does not exist"});
}

// A glTF buffer of 36 bytes (three vertices) as a data URI, and accessors over it.
std::string gltf_with(const std::string& accessors, const std::string& nodes) {
    return R"({"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}], "nodes": )" + nodes +
           R"(, "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}], "accessors": )" + accessors +
           R"(, "bufferViews": [{"buffer": 0, "byteLength": 36}], "buffers": [{"byteLength": 36, "uri": "data:application/octet-stream;base64,AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAA"}]})";
}

TEST(HostileInput, AGltfAccessorClaimingABillionElements) {
    const auto path = dir() / "billion.gltf";
    io::write_file_atomically(
        path, gltf_with(R"([{"bufferView": 0, "componentType": 5126, "count": 1000000000, "type": "VEC3"}])",
                        R"([{"mesh": 0}])"));
    const double mib = refused([&] { geometry::read_gltf(path); },
                               {"billion.gltf", "claims 1000000000 elements, more than its buffer holds"});
    EXPECT_LT(mib, kBoundMiB);
}

TEST(HostileInput, FoundByFuzzing_GltfIndicesThatAreFloats) {
    // Indices read from a float accessor: -1 converted to an unsigned index is undefined (UBSan).
    const auto path = dir() / "float-indices.gltf";
    std::string text = gltf_with(
        R"([{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3"}, {"bufferView": 0, "componentType": 5126, "count": 3, "type": "SCALAR"}])",
        R"([{"mesh": 0}])");
    text.replace(text.find(R"({"POSITION": 0})"), 15, R"({"POSITION": 0}, "indices": 1)");
    io::write_file_atomically(path, text);
    refused([&] { geometry::read_gltf(path); }, {"float-indices.gltf", "holds floats where indices belong"});
}

TEST(HostileInput, FoundByFuzzing_GltfPositionsThatAreNotFinite) {
    // A NaN coordinate in a glb's buffer reached the part analysis, where the shape
    // distribution's bin of a NaN distance is undefined (UBSan; fuzz_glb, 13,747 executions in).
    const auto nan = dir() / "nan-position.gltf";
    std::string text =
        gltf_with(R"([{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3"}])", R"([{"mesh": 0}])");
    const std::string zeros = "AAAAAAAAAAAAAAAAAACAPw", first_is_nan = "AADAfwAAAAAAAAAAAACAPw";
    text.replace(text.find(zeros), zeros.size(), first_is_nan);
    io::write_file_atomically(nan, text);
    refused([&] { geometry::read_gltf(nan); }, {"nan-position.gltf", "vertex 0 at a position that is not finite"});
    // Finite coordinates that a node's scale takes past the float range.
    const auto huge = dir() / "huge-scale.gltf";
    io::write_file_atomically(huge,
                              gltf_with(R"([{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3"}])",
                                        R"([{"mesh": 0, "scale": [1e39, 1e39, 1e39]}])"));
    refused([&] { geometry::read_gltf(huge); }, {"huge-scale.gltf", "not finite"});
}

TEST(HostileInput, AGltfNodeTreeWithACycle) {
    // Node 0's child is node 1, whose child is node 0: walking the tree would never end.
    const auto path = dir() / "cycle.gltf";
    io::write_file_atomically(path,
                              gltf_with(R"([{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3"}])",
                                        R"([{"mesh": 0, "children": [1]}, {"children": [0]}])"));
    refused([&] { geometry::read_gltf(path); }, {"cycle.gltf", "reached twice"});
}

}  // namespace
}  // namespace s2d
