#include "engine/render/device_meshes.h"

#include <algorithm>
#include <cstring>
#include <span>

#include "engine/gpu/check.h"
#include "engine/gpu/image.h"
#include "engine/io/atomic_file.h"

namespace s2d::render {
namespace {

template <typename T>
std::span<const uint8_t> bytes_of(const std::vector<T>& v) {
    return {reinterpret_cast<const uint8_t*>(v.data()), v.size() * sizeof(T)};
}

// Every face corner with its face's normal; faces of no area are skipped, as the CPU reference skips them.
std::vector<float> corners_of(const geometry::Mesh& m) {
    std::vector<float> out;
    out.reserve(m.faces.size() * 3 * DeviceMeshes::kFloatsPerCorner);
    for (const glm::uvec3& f : m.faces) {
        const glm::vec3 p[3] = {m.positions[f.x], m.positions[f.y], m.positions[f.z]};
        glm::vec3 n = glm::cross(p[1] - p[0], p[2] - p[0]);
        const float len = glm::length(n);
        if (!(len > 0.0f)) continue;
        n /= len;
        for (const glm::vec3& q : p) out.insert(out.end(), {q.x, q.y, q.z, n.x, n.y, n.z});
    }
    return out;
}

}  // namespace

uint64_t mesh_content_key(const geometry::Mesh& mesh) {
    const uint64_t parts[2] = {io::checksum(bytes_of(mesh.positions)), io::checksum(bytes_of(mesh.faces))};
    return io::checksum(std::span<const uint8_t>(reinterpret_cast<const uint8_t*>(parts), sizeof parts));
}

DeviceMeshes::DeviceMeshes(gpu::Context& context, size_t budget_bytes) : context_(context), budget_(budget_bytes) {}

void DeviceMeshes::evict_beyond_budget(size_t incoming, const std::vector<uint64_t>& keep) {
    if (bytes_ + incoming <= budget_ || recent_.empty()) return;
    // A frame still in flight may draw from the buffers about to go.
    S2D_VK_CHECK(vkQueueWaitIdle(context_.queue()));
    // Least recently drawn first; never one this picture draws (one picture may exceed the budget).
    for (auto k = recent_.end(); k != recent_.begin() && bytes_ + incoming > budget_;) {
        --k;
        if (std::find(keep.begin(), keep.end(), *k) != keep.end()) continue;
        auto it = entries_.find(*k);
        bytes_ -= size_t(it->second.buffer.size());
        entries_.erase(it);
        k = recent_.erase(k);
    }
}

std::vector<DeviceMesh> DeviceMeshes::acquire(const std::vector<const geometry::Mesh*>& meshes) {
    std::vector<uint64_t> keys;
    keys.reserve(meshes.size());
    for (const geometry::Mesh* m : meshes) keys.push_back(mesh_content_key(*m));

    // The missing ones, each once, staged together.
    struct Pending {
        uint64_t key;
        std::vector<float> corners;
    };
    std::vector<Pending> pending;
    size_t incoming = 0;
    for (size_t i = 0; i < meshes.size(); ++i) {
        if (entries_.count(keys[i])) continue;
        bool seen = false;
        for (const Pending& p : pending) seen = seen || p.key == keys[i];
        if (seen) continue;
        pending.push_back({keys[i], corners_of(*meshes[i])});
        incoming += std::max<size_t>(pending.back().corners.size(), kFloatsPerCorner) * sizeof(float);
    }
    // The ones drawn now are the most recent.
    for (uint64_t k : keys)
        if (auto it = entries_.find(k); it != entries_.end())
            recent_.splice(recent_.begin(), recent_, it->second.recent);
    if (!pending.empty()) {
        evict_beyond_budget(incoming, keys);

        gpu::Buffer staging(context_, std::max<size_t>(incoming, 4), 0, gpu::MemoryKind::Upload);
        uint8_t* out = static_cast<uint8_t*>(staging.mapped());
        std::vector<VkDeviceSize> offsets;
        VkDeviceSize at = 0;
        for (Pending& p : pending) {
            const size_t bytes = std::max<size_t>(p.corners.size(), kFloatsPerCorner) * sizeof(float);
            if (!p.corners.empty()) std::memcpy(out + at, p.corners.data(), p.corners.size() * sizeof(float));
            Entry e;
            e.buffer = gpu::Buffer(context_, bytes, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, gpu::MemoryKind::DeviceLocal);
            e.corners = uint32_t(p.corners.size() / kFloatsPerCorner);
            recent_.push_front(p.key);
            e.recent = recent_.begin();
            bytes_ += size_t(e.buffer.size());
            entries_.emplace(p.key, std::move(e));
            offsets.push_back(at);
            at += bytes;
        }
        context_.submit_and_wait([&](VkCommandBuffer cmd) {
            for (size_t i = 0; i < pending.size(); ++i) {
                const Entry& e = entries_.at(pending[i].key);
                VkBufferCopy copy{
                    offsets[i], 0,
                    std::max<VkDeviceSize>(VkDeviceSize(e.corners) * kFloatsPerCorner * sizeof(float), 4)};
                copy.size = std::min(copy.size, e.buffer.size());
                vkCmdCopyBuffer(cmd, staging.handle(), e.buffer.handle(), 1, &copy);
            }
            gpu::memory_barrier(cmd, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                                VK_PIPELINE_STAGE_2_VERTEX_ATTRIBUTE_INPUT_BIT, VK_ACCESS_2_VERTEX_ATTRIBUTE_READ_BIT);
        });
        uploads_ += pending.size();
    }
    std::vector<DeviceMesh> out;
    out.reserve(meshes.size());
    for (uint64_t k : keys) {
        const Entry& e = entries_.at(k);
        out.push_back({e.buffer.handle(), e.corners});
    }
    return out;
}

}  // namespace s2d::render
