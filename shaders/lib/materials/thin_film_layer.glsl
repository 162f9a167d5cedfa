// A thin film (KHR_materials_iridescence) as a layer on a dielectric interface: the
// film's reflection (lib/thin_film.glsl, the optics) blended with the bare interface's
// by the film factor. The fringes need the beam's mutual coherence across one round
// trip through the film; the energy shares take the film as incoherent.
#ifndef HUYGENS_MATERIALS_THIN_FILM_LAYER_GLSL
#define HUYGENS_MATERIALS_THIN_FILM_LAYER_GLSL
#include "lib/beam.glsl"
#include "lib/thin_film.glsl"
#include "lib/materials/material.glsl"

// The film's mutual coherence μ for `beam` at cosTheta in air (1 without a film).
float filmCoherence(PltMaterial m, Beam beam, float cosTheta, float lambda_nm) {
    return hasFilm(m) ? thinFilmMutualCoherence(sFirstCoherence(beam), lambda_nm, cosTheta, 1.0, m.filmIor,
                                                m.filmThickness_nm)
                      : 1.0;
}

// The dielectric interface's reflection Mueller matrix `bare` with the film blended in.
mat4 filmLayerReflection(PltMaterial m, mat4 bare, float cosTheta, float lambda_nm, float mu) {
    if (!hasFilm(m)) return bare;
    mat4 film =
        thinFilmReflectionMueller(cosTheta, 1.0, m.filmIor, vec2(m.ior, 0.0), m.filmThickness_nm, lambda_nm, mu);
    return bare * (1.0 - m.filmFactor) + film * m.filmFactor;
}
// The same for the unpolarized reflectance, the film incoherent (μ = 0).
float filmLayerReflectance(PltMaterial m, float bare, float cosTheta, float lambda_nm) {
    if (!hasFilm(m)) return bare;
    float film =
        thinFilmReflectanceIncoherent(cosTheta, 1.0, m.filmIor, vec2(m.ior, 0.0), m.filmThickness_nm, lambda_nm);
    return mix(bare, film, m.filmFactor);
}
#endif
