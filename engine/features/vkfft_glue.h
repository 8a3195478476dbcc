#pragma once
/* A small wrapper around VkFFT (vkFFT.h, header-only, 37k lines): the header is compiled in
 * this one translation unit, and the rest of s2d sees four functions. */
#include <stdint.h>
#include <vulkan/vulkan.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef struct S2dFft S2dFft;

/* Plans batched 2D complex-to-complex transforms of n x n single-precision images held
 * interleaved in `buffer` (batches * n * n * 8 bytes). Returns 0 or VkFFT's error code.
 * The pointed-to handles must outlive the plan. */
int s2d_fft_create(S2dFft** out, VkPhysicalDevice* physical, VkDevice* device, VkQueue* queue, VkCommandPool* pool,
                   VkFence* fence, VkBuffer* buffer, uint64_t* buffer_size, uint32_t n, uint32_t batches);
/* Records the forward (inverse = 0) or unnormalised inverse (inverse = 1) transform. */
int s2d_fft_append(S2dFft* fft, VkCommandBuffer* commands, int inverse);
void s2d_fft_destroy(S2dFft* fft);
/* Once per process, before the first plan. */
void s2d_fft_initialise_compiler(void);

#ifdef __cplusplus
}
#endif
