// The RGB → spectrum table of textured base colours (docs/physics/spectrum.md, "Texture
// colours"), shared by the host that builds it and the shaders that read it.
//
// A colour is named by its largest channel i, that channel's value z and the other two
// relative to it: x = rgb[(i+1)%3] / z, y = rgb[(i+2)%3] / z, both in [0, 1]. The table
// holds the sigmoid-polynomial coefficients of the fit at every node of an N³ grid per i:
// x and y uniform, z at smoothstep(smoothstep(k / (N − 1))), dense near black and near
// full reflectance where the coefficients change fastest. Lookups interpolate trilinearly.
#ifndef HUYGENS_UPLIFT_TABLE_H
#define HUYGENS_UPLIFT_TABLE_H
#include "host_device.h"

HD_BEGIN_NAMESPACE

HD_CONST(uint, kUpliftResolution, 32u);
// The buffer, in floats: the N z nodes, then 3 coefficients per node at
// kUpliftResolution + 3 · (((i · N + zi) · N + yi) · N + xi).
HD_CONST(uint, kUpliftCoefficientsOffset, kUpliftResolution);
HD_CONST(uint, kUpliftTableFloats,
         kUpliftResolution + 9u * kUpliftResolution * kUpliftResolution * kUpliftResolution);

HD_END_NAMESPACE

#endif
