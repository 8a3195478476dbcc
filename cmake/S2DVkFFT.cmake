# Debian 12 pairs VkFFT 1.2.26 with glslang 12. glslang 12's glslang_resource_t gained nine
# EXT mesh-shader limits before `limits`, which VkFFT's two built-in resource initialisers do
# not list, so in C++ the nested `limits` braces land on an int and the header does not
# compile. We copy the header into the build tree and add the nine values (glslang's own
# defaults) before `maxDualSourceDrawBuffersEXT`. Nothing else changes; the source tree and
# /usr/include are untouched. Fails loudly if the header no longer looks as expected.
find_file(S2D_VKFFT_HEADER vkFFT.h REQUIRED)
file(READ "${S2D_VKFFT_HEADER}" vkfft_text)
set(vkfft_marker "/* .maxDualSourceDrawBuffersEXT = */ 1,")
string(FIND "${vkfft_text}" "${vkfft_marker}" vkfft_at)
if(vkfft_at EQUAL -1)
  message(FATAL_ERROR "${S2D_VKFFT_HEADER}: expected resource initialiser not found; update cmake/S2DVkFFT.cmake")
endif()
string(REPLACE "${vkfft_marker}"
  "/* EXT mesh limits added for glslang 12 */ 256, 512, 32, 1, 1, 32, 1, 1, 4,\n${vkfft_marker}"
  vkfft_text "${vkfft_text}")
set(S2D_VKFFT_INCLUDE_DIR "${CMAKE_BINARY_DIR}/vkfft")
file(WRITE "${S2D_VKFFT_INCLUDE_DIR}/vkFFT_s2d.h.tmp" "${vkfft_text}")
file(COPY_FILE "${S2D_VKFFT_INCLUDE_DIR}/vkFFT_s2d.h.tmp" "${S2D_VKFFT_INCLUDE_DIR}/vkFFT_s2d.h" ONLY_IF_DIFFERENT)
