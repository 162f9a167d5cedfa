#version 460
// Test kernel for the optics GLSL library (placeholder until it lands).
layout(local_size_x = 1) in;
void main() {}
