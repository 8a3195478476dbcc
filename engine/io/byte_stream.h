#pragma once
// Little-endian binary encoding of plain values, for s2d's own files. The reader checks every
// read against the end of its bytes and throws FileError naming what it was reading, so a
// damaged file is refused, never half-read.
#include <cstdint>
#include <cstring>
#include <span>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "engine/io/atomic_file.h"

namespace s2d::io {

class ByteWriter {
public:
    template <typename T>
    void pod(const T& v) {
        static_assert(std::is_trivially_copyable_v<T>);
        const auto* p = reinterpret_cast<const uint8_t*>(&v);
        bytes_.insert(bytes_.end(), p, p + sizeof(T));
    }
    void u32(uint32_t v) { pod(v); }
    void u64(uint64_t v) { pod(v); }
    void f32(float v) { pod(v); }
    void vec3(glm::vec3 v) { pod(v); }
    void string(const std::string& s) {
        u32(uint32_t(s.size()));
        bytes_.insert(bytes_.end(), s.begin(), s.end());
    }
    template <typename T>
    void array(const std::vector<T>& v) {
        static_assert(std::is_trivially_copyable_v<T>);
        u64(v.size());
        const auto* p = reinterpret_cast<const uint8_t*>(v.data());
        bytes_.insert(bytes_.end(), p, p + v.size() * sizeof(T));
    }
    const std::vector<uint8_t>& bytes() const { return bytes_; }
    std::vector<uint8_t>& bytes() { return bytes_; }

private:
    std::vector<uint8_t> bytes_;
};

class ByteReader {
public:
    // `what` names the data in error messages, e.g. "chairs.s2db, section models".
    ByteReader(std::span<const uint8_t> bytes, std::string what) : bytes_(bytes), what_(std::move(what)) {}

    template <typename T>
    T pod(const char* field) {
        static_assert(std::is_trivially_copyable_v<T>);
        need(sizeof(T), field);
        T v;
        std::memcpy(&v, bytes_.data() + at_, sizeof(T));
        at_ += sizeof(T);
        return v;
    }
    uint32_t u32(const char* field) { return pod<uint32_t>(field); }
    uint64_t u64(const char* field) { return pod<uint64_t>(field); }
    float f32(const char* field) { return pod<float>(field); }
    glm::vec3 vec3(const char* field) { return pod<glm::vec3>(field); }
    std::string string(const char* field) {
        uint32_t n = u32(field);
        need(n, field);
        std::string s(reinterpret_cast<const char*>(bytes_.data() + at_), n);
        at_ += n;
        return s;
    }
    template <typename T>
    std::vector<T> array(const char* field) {
        uint64_t n = u64(field);
        if (n > (bytes_.size() - at_) / sizeof(T))
            fail(field, "claims " + std::to_string(n) + " elements, more than remain");
        std::vector<T> v(static_cast<size_t>(n));
        // An empty vector's data() may be null, and memcpy from or to null is undefined even
        // for no bytes (UBSan, found by fuzzing).
        if (n != 0) std::memcpy(v.data(), bytes_.data() + at_, size_t(n) * sizeof(T));
        at_ += size_t(n) * sizeof(T);
        return v;
    }
    bool at_end() const { return at_ == bytes_.size(); }
    size_t position() const { return at_; }
    [[noreturn]] void fail(const char* field, const std::string& problem) const {
        throw FileError(what_ + ": " + field + " at byte " + std::to_string(at_) + ": " + problem);
    }

private:
    void need(size_t n, const char* field) const {
        if (n > bytes_.size() - at_)
            fail(field, "truncated (needs " + std::to_string(n) + " bytes, " + std::to_string(bytes_.size() - at_) +
                            " remain)");
    }
    std::span<const uint8_t> bytes_;
    std::string what_;
    size_t at_ = 0;
};

}  // namespace s2d::io
