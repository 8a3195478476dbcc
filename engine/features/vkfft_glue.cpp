#include "engine/features/vkfft_glue.h"

#include <stdlib.h>
#include <string.h>

#define VKFFT_BACKEND 0
// The copy made at configure time by cmake/S2DVkFFT.cmake (see there for why).
#include "vkFFT_s2d.h"

struct S2dFft {
    VkFFTApplication app;
};

void s2d_fft_initialise_compiler(void) { glslang_initialize_process(); }

int s2d_fft_create(S2dFft** out, VkPhysicalDevice* physical, VkDevice* device, VkQueue* queue, VkCommandPool* pool,
                   VkFence* fence, VkBuffer* buffer, uint64_t* buffer_size, uint32_t n, uint32_t batches) {
    S2dFft* fft = static_cast<S2dFft*>(calloc(1, sizeof(S2dFft)));
    if (!fft) return VKFFT_ERROR_MALLOC_FAILED;
    VkFFTConfiguration c;
    memset(&c, 0, sizeof c);
    c.FFTdim = 2;
    c.size[0] = n;
    c.size[1] = n;
    c.numberBatches = batches;
    c.physicalDevice = physical;
    c.device = device;
    c.queue = queue;
    c.commandPool = pool;
    c.fence = fence;
    c.isCompilerInitialized = 1;
    c.buffer = buffer;
    c.bufferSize = buffer_size;
    VkFFTResult r = initializeVkFFT(&fft->app, c);
    if (r != VKFFT_SUCCESS) {
        free(fft);
        return (int)r;
    }
    *out = fft;
    return 0;
}

int s2d_fft_append(S2dFft* fft, VkCommandBuffer* commands, int inverse) {
    VkFFTLaunchParams launch;
    memset(&launch, 0, sizeof launch);
    launch.commandBuffer = commands;
    return (int)VkFFTAppend(&fft->app, inverse ? 1 : -1, &launch);
}

void s2d_fft_destroy(S2dFft* fft) {
    if (!fft) return;
    deleteVkFFT(&fft->app);
    free(fft);
}
