// The conductor interface (metallic >= 0.5): a complex index n + iκ from the base colour
// (lib/metals.glsl conductorIndexFromBaseColor), or a named metal's measured table
// (the material's "huygens" extras), which the interface's Fresnel code takes
// (lib/materials/interface.glsl). Its lobes are the rough interface's
// (lib/materials/coated.glsl, with no base under it); a grating may sit on it.
#ifndef HUYGENS_MATERIALS_CONDUCTOR_GLSL
#define HUYGENS_MATERIALS_CONDUCTOR_GLSL
#include "lib/fresnel.glsl"
#include "lib/metals.glsl"
#include "lib/materials/material.glsl"

// Whether the interface is a conductor: a conductor, or a grating ruled on one.
bool conductorInterface(PltMaterial m) { return isConductor(m) || (isGrating(m) && m.conductorBase); }

// n + iκ at λ: the named metal's table, or the base-colour mapping.
vec2 conductorIndex(PltMaterial m, float lambda_nm) {
    return m.metal != kInvalidIndex ? metalIndex(m.metal, lambda_nm)
                                    : conductorIndexFromBaseColor(m.baseColor, lambda_nm);
}
#endif
