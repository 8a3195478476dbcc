#version 460
#extension GL_GOOGLE_include_directive : require
// The dot product of a query's TF-IDF histogram with every indexed image's (engine/index/
// tfidf.h), one invocation per image: the image's words ascending, each weight times the
// query's weight of that word, summed in double. Products of two floats are exact in double,
// and a word the query lacks adds an exact zero, so the sums are the CPU inverted index's bit
// for bit; the host divides by the norms as the CPU does.
#extension GL_EXT_buffer_reference : require
#extension GL_EXT_shader_explicit_arithmetic_types_int64 : require
#extension GL_EXT_shader_explicit_arithmetic_types_float64 : require
#include "shared/score_push.h"

layout(local_size_x = 64) in;
layout(set = 0, binding = 0) uniform usamplerBuffer first_entry;
layout(set = 0, binding = 1) uniform usamplerBuffer entry_word;
layout(set = 0, binding = 2) uniform samplerBuffer entry_weight;
layout(set = 0, binding = 3) uniform samplerBuffer query_weight;
layout(buffer_reference, std430, buffer_reference_align = 8) writeonly buffer Dots { float64_t d[]; };
layout(push_constant, std430) uniform PushBlock { ScorePush pc; };

void main() {
    uint image = gl_GlobalInvocationID.x;
    if (image >= pc.images) return;
    int begin = int(texelFetch(first_entry, int(image)).x), end = int(texelFetch(first_entry, int(image) + 1).x);
    float64_t dot = 0.0lf;
    for (int e = begin; e < end; ++e) {
        int word = int(texelFetch(entry_word, e).x);
        dot += float64_t(texelFetch(entry_weight, e).x) * float64_t(texelFetch(query_weight, word).x);
    }
    Dots(pc.dots).d[image] = dot;
}
