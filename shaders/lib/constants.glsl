// Mathematical constants, defined once for every GLSL file (C++ uses std::numbers).
#ifndef HUYGENS_CONSTANTS_GLSL
#define HUYGENS_CONSTANTS_GLSL

const float kPi = 3.14159265358979323846;
const float kInvPi = 0.31830988618379067154;

#endif
