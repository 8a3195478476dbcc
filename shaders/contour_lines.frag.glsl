#version 460
#extension GL_GOOGLE_include_directive : require
layout(location = 0) out float line;

void main() {
    line = 1.0;
}
