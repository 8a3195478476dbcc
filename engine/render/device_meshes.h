#pragma once
// Meshes on the device for the shaded renderer: each mesh's face corners (position and face
// normal) in a device-local vertex buffer of its own, uploaded once and found again by content
// (an XXH3 of its vertices and faces), so a part drawn in a thumbnail, then in the design, then
// from every orbiting view is copied to the device one time. The buffers are bounded by a byte
// budget; past it the least recently drawn go (after the queue is idle, since a frame in flight
// may still read them).
#include <cstdint>
#include <list>
#include <unordered_map>
#include <vector>

#include "engine/geometry/mesh.h"
#include "engine/gpu/buffer.h"

namespace s2d::render {

struct DeviceMesh {
    VkBuffer buffer = VK_NULL_HANDLE;
    uint32_t corners = 0;  // three per face of non-zero area
};

class DeviceMeshes {
public:
    static constexpr uint32_t kFloatsPerCorner = 6;  // position, face normal

    explicit DeviceMeshes(gpu::Context& context, size_t budget_bytes = size_t(256) << 20);

    // The device copies of `meshes`, in order; the ones not there yet are uploaded together in
    // one submission that has finished when this returns.
    std::vector<DeviceMesh> acquire(const std::vector<const geometry::Mesh*>& meshes);

    size_t resident_bytes() const { return bytes_; }
    size_t resident_meshes() const { return entries_.size(); }
    size_t uploads() const { return uploads_; }  // meshes uploaded so far (a test sees that a repeat draws without one)

private:
    struct Entry {
        gpu::Buffer buffer;
        uint32_t corners = 0;
        std::list<uint64_t>::iterator recent;  // its place in recent_
    };
    void evict_beyond_budget(size_t incoming, const std::vector<uint64_t>& keep);

    gpu::Context& context_;
    size_t budget_;
    size_t bytes_ = 0;
    size_t uploads_ = 0;
    std::unordered_map<uint64_t, Entry> entries_;  // by content
    std::list<uint64_t> recent_;                   // most recently drawn first
};

// The key DeviceMeshes files a mesh under.
uint64_t mesh_content_key(const geometry::Mesh& mesh);

}  // namespace s2d::render
