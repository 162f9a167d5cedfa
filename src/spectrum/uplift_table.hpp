// RGB → spectrum for texture colours: a table of fitted sigmoid coefficients over the
// colour cube (layout: shaders/shared/uplift_table.h), built at build time by
// huygens-uplift-table and embedded in the library, and looked up per texel.
#pragma once
#include <span>
#include <vector>

#include <glm/glm.hpp>

namespace huygens::spectrum {

// Fits every node (a few seconds: each fit starts from its neighbour's solution).
std::vector<float> buildUpliftTable();

// The table embedded in the library (generated from buildUpliftTable at build time).
std::span<const float> embeddedUpliftTable();

// The shaders' lookup (lib/spectrum.glsl upliftCoefficients), in C++ for tests: the
// trilinearly interpolated coefficients of the colour rgb (clamped to [0, 1]).
glm::vec3 lookupUplift(std::span<const float> table, const glm::vec3& rgb);

}  // namespace huygens::spectrum
