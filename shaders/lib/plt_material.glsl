// Materials for the PLT passes (issue #3): what a glTF material becomes, how the sample
// pass picks a lobe at the hero wavelength, and the Mueller operators the solve pass
// applies to a beam for a given lobe (docs/physics.md "Materials").
//
//   diffuse    a dielectric whose specular layer is off (KHR_materials_specular factor 0)
//              and that has no film: Lambertian, depolarizing, reflectance = the uplifted
//              base colour.
//   coated     any other dielectric (metallic < 0.5): a dielectric interface
//              (KHR_materials_ior, specularFactor), optionally carrying a thin film
//              (KHR_materials_iridescence), over the Lambertian base.
//   conductor  metallic >= 0.5: complex index from the base colour, or of a named metal
//              in the extras ({"huygens": {"metal": "gold"}}).
//   glass      KHR_materials_transmission t > 0 (factor × texture): a dielectric interface
//              that reflects, and refracts t of what it lets through (tinted by the base
//              colour); the other 1 − t goes to the Lambertian base, as on a coated
//              surface, seen from the front (glTF's mix of the BTDF and the diffuse base).
//   grating    a 1D grating in the material's extras, on the conductor or dielectric
//              interface above: reflected orders (dispersive delta lobes).
// The interface of coated and conductor surfaces is rough (glTF roughness): its coherent
// fraction α_c(λ, θi, θo) reflects as a mirror (a delta lobe), the rest as a GGX glossy
// lobe (lib/microfacet.glsl). Below kGlossyMinAlpha the whole interface is a mirror.
// Not yet: rough gratings.
#ifndef HUYGENS_PLT_MATERIAL_GLSL
#define HUYGENS_PLT_MATERIAL_GLSL
#extension GL_EXT_control_flow_attributes : require
#include "lib/beam.glsl"
#include "lib/emission.glsl"
#include "lib/fresnel.glsl"
#include "lib/grating.glsl"
#include "lib/metals.glsl"
#include "lib/microfacet.glsl"
#include "lib/sampling.glsl"
#include "lib/scene_buffers.glsl"
#include "lib/spectrum.glsl"
#include "lib/surface.glsl"
#include "lib/textures.glsl"
#include "lib/thin_film.glsl"
#include "lib/uplift.glsl"
#include "shared/plt_layout.h"

const uint kMaterialDiffuse = 0u;
const uint kMaterialCoated = 1u;
const uint kMaterialConductor = 2u;
const uint kMaterialGlass = 3u;
const uint kMaterialGrating = 4u;
// kGlossyMinAlpha (shared/scene_features.h): the GGX α below which the glossy lobe is
// folded into the mirror (roughness < 0.1): a lobe narrower than ~0.6° cannot be told
// from a mirror at image resolution, and sampling it against area lights would only make
// fireflies (docs/physics.md "Rough interfaces").

struct PltMaterial {
    uint kind;
    vec3 reflectance;      // sigmoid coefficients of the base colour
    vec3 baseColor;        // linear RGB factor x texture (conductor index mapping)
    float ior;
    float dispersion;      // KHR_materials_dispersion: 20 / Abbe number (glass)
    float transmission;    // KHR_materials_transmission factor × texture: glass's refracted share
    float specularWeight;  // KHR_materials_specular: scales a dielectric's interface
    float alpha;           // GGX α of the glossy lobe; 0: the interface is a mirror
    float heightRms_nm;    // RMS height behind the coherent fraction (0: smooth)
    float filmFactor;
    float filmIor;
    float filmThickness_nm;
    vec4 emission;         // lib/spectrum.glsl emissionSpectrum coefficients; w = 0: none
    bool conductorBase;    // grating: on a conductor (else on the dielectric)
    bool gratingTransmits; // grating on glass (KHR_materials_transmission): transmitted orders too
    uint metal;            // named metal (extras) or kInvalidIndex: the base-colour mapping
    GpuGrating grating;
    vec3 gratingVector;    // ĝ in world space
    // Whether the side the shading normal is turned to (the viewer's) is the geometric
    // front: which side of glass is air. Set by whoever knows the viewer (pltMaterial
    // cannot): the solve's path vertices and sampleLobe; true otherwise (resampling
    // receivers, which are never glass).
    bool viewerInFront;
};

// The kinds, each false by constant where the scene lacks the feature (shared/
// scene_features.h): the compiler drops the code behind them.
bool isGrating(PltMaterial m) { return sceneHas(kSceneFeatureGrating) && m.kind == kMaterialGrating; }
bool isGlass(PltMaterial m) { return sceneHas(kSceneFeatureTransmission) && m.kind == kMaterialGlass; }
bool isConductor(PltMaterial m) { return sceneHas(kSceneFeatureConductor) && m.kind == kMaterialConductor; }
bool isCoated(PltMaterial m) { return sceneHas(kSceneFeatureCoated) && m.kind == kMaterialCoated; }
bool hasFilm(PltMaterial m) { return sceneHas(kSceneFeatureFilm) && m.filmFactor > 0.0; }

// ĝ on a surface of normal n: at orientation 0, world +x projected onto the surface (+z
// where the surface faces ±x), the same on every triangle of a plate, whatever its
// meshing. (UV tangents would let textures orient it; we load no tangents yet.)
vec3 surfaceGratingVector(vec3 n, float orientation_rad) {
    vec3 axis = abs(n.x) < 0.9 ? vec3(1.0, 0.0, 0.0) : vec3(0.0, 0.0, 1.0);
    return gratingVector(n, axis, orientation_rad);
}

PltMaterial pltMaterial(SurfacePoint p) {
    GpuMaterial g = materials[p.material];
    GpuMaterialSpectrum spectrum = materialSpectra[p.material];
    PltMaterial m;
    vec4 base = g.baseColor;
    m.reflectance = spectrum.reflectance;  // fitted on the host for the factor alone
    if (sceneHas(kSceneFeatureTextures) && g.baseColorTexture != kInvalidIndex) {
        // factor × texel is a new colour: uplifted per texel through the table.
        base *= sampleTexture(g.baseColorTexture, p.uv, true);
        m.reflectance = upliftCoefficients(base.rgb);
    }
    m.baseColor = base.rgb;
    m.ior = g.ior;
    m.dispersion = g.dispersion;
    m.specularWeight = clamp(g.specular, 0.0, 1.0);
    // glTF's metallic-roughness texture: roughness in green, metalness in blue (linear).
    float roughness = g.roughness;
    float metallic = g.metallic;
    if (sceneHas(kSceneFeatureTextures) && g.metallicRoughnessTexture != kInvalidIndex) {
        vec4 texel = sampleTexture(g.metallicRoughnessTexture, p.uv, false);
        roughness *= texel.g;
        metallic *= texel.b;
    }
    float alpha = roughness * roughness;
    m.alpha = sceneHas(kSceneFeatureGlossy) && alpha >= kGlossyMinAlpha ? alpha : 0.0;
    m.heightRms_nm = m.alpha > 0.0 ? roughnessToHeightRms_nm(roughness) : 0.0;
    // KHR_materials_iridescence: the factor times the texture's red channel; the thickness
    // from minimum to maximum by the thickness texture's green channel (the maximum
    // without one).
    m.filmFactor = sceneHas(kSceneFeatureFilm) ? g.filmFactor : 0.0;
    if (sceneHas(kSceneFeatureTextures) && g.filmTexture != kInvalidIndex)
        m.filmFactor *= sampleTexture(g.filmTexture, p.uv, false).r;
    m.filmIor = g.filmIor;
    m.filmThickness_nm = g.filmThicknessMax_nm;
    if (sceneHas(kSceneFeatureTextures) && g.filmThicknessTexture != kInvalidIndex)
        m.filmThickness_nm = mix(g.filmThicknessMin_nm, g.filmThicknessMax_nm,
                                 sampleTexture(g.filmThicknessTexture, p.uv, false).g);
    m.emission = sceneHas(kSceneFeatureAreaLights) ? surfaceEmission(p.material, p.uv) : vec4(0.0);
    m.grating = materialGratings[p.material];
    m.conductorBase = sceneHas(kSceneFeatureConductor) && metallic >= 0.5;
    // KHR_materials_transmission: the factor times the texture's red channel (linear).
    m.transmission = sceneHas(kSceneFeatureTransmission) ? g.transmission : 0.0;
    if (sceneHas(kSceneFeatureTransmission) && sceneHas(kSceneFeatureTextures) && g.transmissionTexture != kInvalidIndex)
        m.transmission *= sampleTexture(g.transmissionTexture, p.uv, false).r;
    m.gratingTransmits = sceneHas(kSceneFeatureTransmission) && !m.conductorBase && m.transmission > 0.0;
    m.metal = g.metal;
    m.viewerInFront = true;
    m.gratingVector = surfaceGratingVector(p.shadingNormal, m.grating.orientation_rad);
    if (sceneHas(kSceneFeatureGrating) && m.grating.profile != kGratingProfileNone) m.kind = kMaterialGrating;
    else if (sceneHas(kSceneFeatureTransmission) && m.transmission > 0.0) m.kind = kMaterialGlass;
    else if (m.conductorBase) m.kind = kMaterialConductor;
    else if (sceneHas(kSceneFeatureCoated) && (m.specularWeight > 0.0 || m.filmFactor > 0.0)) m.kind = kMaterialCoated;
    else m.kind = kMaterialDiffuse;
    // Smooth surfaces: gratings have no glossy lobe yet.
    if (isGrating(m) || m.kind == kMaterialDiffuse) m.alpha = 0.0;
    return m;
}

vec4 diffuseReflectance(PltMaterial m, vec4 lambda_nm) {
    return sigmoidPolynomial4(m.reflectance, lambda_nm);
}

bool conductorInterface(PltMaterial m) {
    return isConductor(m) || (isGrating(m) && m.conductorBase);
}
// n + iκ of a conductor interface: the named metal's table, or the base-colour mapping.
vec2 conductorIndex(PltMaterial m, float lambda_nm) {
    return m.metal != kInvalidIndex ? metalIndex(m.metal, lambda_nm) : conductorIndexFromBaseColor(m.baseColor, lambda_nm);
}

// The interface's Mueller matrix for reflection at cosTheta (beam in the Fresnel frame),
// with the film blended in by its factor. mu: the film's mutual coherence.
mat4 interfaceReflection(PltMaterial m, float cosTheta, float lambda_nm, float mu) {
    if (conductorInterface(m)) return fresnelReflectionMueller(cosTheta, 1.0, conductorIndex(m, lambda_nm));
    mat4 bare = fresnelReflectionMueller(cosTheta, 1.0, vec2(m.ior, 0.0));
    if (hasFilm(m)) {
        mat4 film = thinFilmReflectionMueller(cosTheta, 1.0, m.filmIor, vec2(m.ior, 0.0), m.filmThickness_nm,
                                              lambda_nm, mu);
        bare = bare * (1.0 - m.filmFactor) + film * m.filmFactor;
    }
    return isGlass(m) ? bare : bare * m.specularWeight;
}

// Unpolarized reflectance of the interface, with the film taken as incoherent (μ = 0):
// the energy shares behind the diffuse base's transmission, the lobe choice, Russian
// roulette and the response target. A small part of interfaceReflection's code: every
// inlined copy of the Mueller version costs llvmpipe seconds of compile time
// (docs/performance.md "Shader compile time").
float interfaceReflectance(PltMaterial m, float cosTheta, float lambda_nm) {
    if (conductorInterface(m)) return fresnelReflectanceUnpolarized(cosTheta, 1.0, conductorIndex(m, lambda_nm));
    float bare = fresnelReflectanceUnpolarized(cosTheta, 1.0, vec2(m.ior, 0.0));
    if (hasFilm(m)) {
        float film = thinFilmReflectanceIncoherent(cosTheta, 1.0, m.filmIor, vec2(m.ior, 0.0), m.filmThickness_nm,
                                                   lambda_nm);
        bare = mix(bare, film, m.filmFactor);
    }
    return isGlass(m) ? bare : bare * m.specularWeight;
}

bool hasInterfaceLobes(PltMaterial m) { return isCoated(m) || isConductor(m); }
// Glass that refracts only part of what enters (transmission < 1) has the Lambertian base
// for the rest, on its front: seen from inside, that share is absorbed.
bool glassHasBase(PltMaterial m) { return isGlass(m) && m.transmission < 1.0 && m.viewerInFront; }
bool hasDiffuseBase(PltMaterial m) { return m.kind == kMaterialDiffuse || isCoated(m) || glassHasBase(m); }
bool hasGlossyLobe(PltMaterial m) { return sceneHas(kSceneFeatureGlossy) && m.alpha > 0.0 && hasInterfaceLobes(m); }
// Rough glass: glossy reflection and transmission (lib/glass.glsl).
bool hasGlassGlossy(PltMaterial m) { return sceneHas(kSceneFeatureGlossy) && m.alpha > 0.0 && isGlass(m); }
// Whether the BSDF has a non-delta part (diffuse or glossy): what NEE works with.
bool hasNonDeltaLobe(PltMaterial m) { return hasDiffuseBase(m) || hasGlossyLobe(m) || hasGlassGlossy(m); }
// Whether x1 on this material is a reservoir receiver (docs/resampling.md): non-delta
// reflection. Glass (rough, or with a diffuse base) is solved per pixel as in plt: its
// receivers would need the media of both sides and light from behind.
bool resamplesAt(PltMaterial m) { return (hasDiffuseBase(m) || hasGlossyLobe(m)) && !isGlass(m); }
// Whether any material of the scene has a delta lobe (mirror, refraction, grating order).
bool sceneHasDeltaLobes() {
    return sceneHas(kSceneFeatureGrating | kSceneFeatureTransmission | kSceneFeatureConductor | kSceneFeatureCoated);
}

// The share of a rough interface's reflection that stays coherent (the mirror lobe).
float mirrorFraction(PltMaterial m, float cosIn, float cosOut, float lambda_nm) {
    return m.alpha > 0.0 ? coherentFraction(cosIn, cosOut, m.heightRms_nm, lambda_nm) : 1.0;
}

// Probabilities of the mirror, glossy and diffuse lobes (x, y, z; they sum to 1) for a
// viewer at cosView: each lobe's expected share of the reflected energy at the hero
// wavelength, mixed with 10% spread evenly over the lobes that exist at any wavelength,
// so a lobe dark at the hero is still sampled where it is bright at the others.
vec3 lobeProbabilities(PltMaterial m, float cosView, float heroLambda_nm) {
    float specular = hasInterfaceLobes(m) ? interfaceReflectance(m, cosView, heroLambda_nm) : 0.0;
    float mirrorShare = mirrorFraction(m, cosView, cosView, heroLambda_nm);
    float diffuse = hasDiffuseBase(m) ? (1.0 - specular) * sigmoidPolynomial(m.reflectance, heroLambda_nm) : 0.0;
    vec3 energy = vec3(specular * mirrorShare, specular * (1.0 - mirrorShare), diffuse);
    // Which lobes exist: the coherent fraction is largest at long wavelengths.
    vec3 exists = vec3(hasInterfaceLobes(m) && mirrorFraction(m, cosView, cosView, kLambdaMax_nm) > 1e-4 ? 1.0 : 0.0,
                       hasGlossyLobe(m) ? 1.0 : 0.0, hasDiffuseBase(m) ? 1.0 : 0.0);
    float total = dot(energy, vec3(1.0));
    float lobes = dot(exists, vec3(1.0));
    if (lobes == 0.0) return vec3(0.0);
    vec3 even = exists / lobes;
    return total > 1e-8 ? 0.9 * energy / total + 0.1 * even : even;
}

// GGX with isotropic α needs only cosines: the local vector with the given z.
vec3 ggxLocal(float cosTheta) { return vec3(sqrt(max(0.0, 1.0 - cosTheta * cosTheta)), 0.0, cosTheta); }

#include "lib/glass.glsl"

// Solid-angle pdf of the glossy lobe's VNDF sampling of toLight, seen from toViewer.
float glossyLobePdf(PltMaterial m, vec3 n, vec3 toViewer, vec3 toLight) {
    float cosView = dot(n, toViewer);
    vec3 sum = toViewer + toLight;
    if (cosView <= 0.0 || dot(sum, sum) <= 1e-12) return 0.0;
    vec3 h = normalize(sum);
    if (dot(toViewer, h) <= 0.0) return 0.0;
    return ggxG1(ggxLocal(cosView), m.alpha) * ggxD(ggxLocal(dot(n, h)), m.alpha) / (4.0 * cosView);
}

// Solid-angle pdf of the non-delta lobes having sampled toLight (what the sample pass
// records for them, and what NEE's MIS compares with).
// p: lobeProbabilities at the viewer's angle.
float nonDeltaPdf(PltMaterial m, vec3 p, vec3 n, vec3 toViewer, vec3 toLight) {
    float pdf = p.z * cosineHemispherePdf(dot(n, toLight));
    if (p.y > 0.0) pdf += p.y * glossyLobePdf(m, n, toViewer, toLight);
    return pdf;
}
float nonDeltaPdf(PltMaterial m, vec3 n, vec3 toViewer, vec3 toLight, float heroLambda_nm) {
    if (!hasNonDeltaLobe(m)) return 0.0;
    if (isGlass(m)) {
        vec2 media = glassMedia(m, m.viewerInFront, heroLambda_nm);
        float cosView = max(dot(n, toViewer), 1e-4);
        float pBase = glassBaseProbability(m, cosView, heroLambda_nm);
        return glassNonDeltaPdf(m, n, toViewer, toLight, media, pBase,
                                glassCoherentProbability(m, media, cosView, heroLambda_nm));
    }
    return nonDeltaPdf(m, lobeProbabilities(m, max(dot(n, toViewer), 1e-4), heroLambda_nm), n, toViewer, toLight);
}

// f · cos θ_light of the diffuse base per wavelength. A coated base sees light that
// crossed the interface twice: (1 − R_in)(1 − R_out), R at the macro-normal.
vec4 diffuseFactor(PltMaterial m, float cosLight, float cosView, vec4 lambda_nm) {
    vec4 factor = diffuseReflectance(m, lambda_nm) * (kInvPi * max(cosLight, 0.0));
    if (isGlass(m)) factor *= 1.0 - m.transmission;
    if (isCoated(m) || isGlass(m)) {
        // One loop over (wavelength, crossing): the interface is a lot of code, and each
        // unrolled copy costs llvmpipe compile time (docs/performance.md).
        [[dont_unroll]] for (uint k = 0u; k < 8u; ++k) {
            float cosTheta = max(k < 4u ? cosLight : cosView, 1e-4);
            factor[k & 3u] *= 1.0 - interfaceReflectance(m, cosTheta, lambda_nm[k & 3u]);
        }
    }
    return factor;
}

// The glossy lobe's f · cos θ_light without Fresnel: D G2 / (4 cos θ_view).
float glossyFactor(PltMaterial m, vec3 n, vec3 toViewer, vec3 toLight) {
    float cosLight = dot(n, toLight);
    float cosView = dot(n, toViewer);
    if (cosLight <= 0.0 || cosView <= 0.0) return 0.0;
    vec3 h = normalize(toLight + toViewer);
    return ggxD(ggxLocal(dot(n, h)), m.alpha) * ggxG2(ggxLocal(cosView), ggxLocal(cosLight), m.alpha) /
           (4.0 * cosView);
}

// The non-delta lobes' f · cos per wavelength for unpolarized light, the film taken as
// incoherent: Russian roulette and the reservoirs' response target.
vec4 nonDeltaResponse(PltMaterial m, vec3 n, vec3 toViewer, vec3 toLight, vec4 lambda_nm) {
    float cosLight = dot(n, toLight);
    float cosView = dot(n, toViewer);
    vec4 value = hasDiffuseBase(m) ? diffuseFactor(m, cosLight, cosView, lambda_nm) : vec4(0.0);
    if (hasGlassGlossy(m)) return value + glassGlossyResponse(m, n, toViewer, toLight, lambda_nm);
    if (hasGlossyLobe(m) && cosLight > 0.0) {
        float cosH = max(dot(toLight, normalize(toLight + toViewer)), 1e-4);
        float lobe = glossyFactor(m, n, toViewer, toLight);
        [[dont_unroll]] for (uint i = 0u; i < 4u; ++i)
            value[i] += lobe * interfaceReflectance(m, cosH, lambda_nm[i]) *
                        (1.0 - mirrorFraction(m, cosLight, cosView, lambda_nm[i]));
    }
    return value;
}

// Whether a lobe crosses the surface (the next vertex is on the far side).
bool lobeTransmits(uint lobe) {
    uint kind = lobe & 0xffu;
    return sceneHas(kSceneFeatureTransmission) &&
           (kind == kLobeSpecularTransmission || kind == kLobeGratingTransmission || kind == kLobeGlossyTransmission);
}

// The indices the incident and outgoing beams of a grating order travel in at λ: air on
// both sides, except that a grating on glass reflects inside the medium its viewer is in
// and transmits into the other (media = glassMedia: viewer side, far side).
vec2 gratingOrderMedia(PltMaterial m, vec2 media, bool transmit) {
    if (!m.gratingTransmits) return vec2(1.0);
    return transmit ? media : media.xx;
}

struct LobeSample {
    vec3 direction;  // leaving the surface (toward the next vertex)
    float pdf;       // solid angle, or a probability for delta lobes
    uint lobe;       // kind | flags (shared/plt_layout.h)
    float weight;    // hero f cos / pdf estimate, for Russian roulette
};

// n: the shading normal on the side `toViewer` is on; viewerInFront: that side is the
// geometric front. u: three uniforms.
LobeSample sampleLobe(PltMaterial m, vec3 n, vec3 toViewer, bool viewerInFront, float heroLambda_nm, vec3 u) {
    LobeSample s;
    float cosView = max(dot(n, toViewer), 1e-4);
    vec3 mirror = reflect(-toViewer, n);
    if (isGrating(m)) {
        // On glass: reflected or transmitted orders, in proportion to the Fresnel split at
        // the hero (u.x); then an order by the profile's efficiencies (u.z). The beam's
        // coherence is unknown here: the solve pass weights the order with it.
        vec2 media = glassMedia(m, viewerInFront, heroLambda_nm);
        float reflectance = m.gratingTransmits ? fresnelReflectanceUnpolarized(cosView, media.x, vec2(media.y, 0.0))
                                               : interfaceReflectance(m, cosView, heroLambda_nm);
        float pReflect = m.gratingTransmits ? reflectProbability(reflectance) : 1.0;
        bool transmit = u.x >= pReflect;
        vec2 indices = gratingOrderMedia(m, media, transmit);
        float weights[kGratingSlots];
        gratingOrderWeights(m.grating, -toViewer, n, m.gratingVector, heroLambda_nm, indices.x, indices.y, transmit,
                            1.0, weights);
        float pmf;
        int order = sampleGratingOrder(weights, u.z, pmf);
        vec3 outgoing;
        if (!gratingOrderDirection(-toViewer, n, m.gratingVector, order, heroLambda_nm, m.grating.pitch_um, indices.x,
                                   indices.y, transmit, outgoing)) {
            // Every order evanescent: the light stays in the specular order, which a
            // transmission cannot have here (it would be totally reflected).
            outgoing = mirror;
            if (transmit) pmf = 0.0;
        }
        s.direction = outgoing;
        s.pdf = (transmit ? 1.0 - pReflect : pReflect) * pmf;
        bool dispersive = order != 0 || (transmit && m.dispersion > 0.0);
        s.lobe = (transmit ? kLobeGratingTransmission : kLobeGratingOrder) | kVertexDelta | (uint(order + 128) << 8) |
                 (dispersive ? kVertexDispersive : 0u);
        s.weight = transmit ? (1.0 - reflectance) / (1.0 - pReflect) : reflectance / pReflect;
        return s;
    }
    if (isGlass(m)) {
        m.viewerInFront = viewerInFront;
        vec2 media = glassMedia(m, viewerInFront, heroLambda_nm);
        // u.z (reused) picks the diffuse base, the coherent (delta) part or the rough
        // glossy part, in that order along [0, 1).
        float pBase = glassBaseProbability(m, cosView, heroLambda_nm);
        float pCoherent = glassCoherentProbability(m, media, cosView, heroLambda_nm);
        float pDelta = (1.0 - pBase) * pCoherent;
        bool glossy = hasGlassGlossy(m) && u.z >= pBase + pDelta;
        if (u.z < pBase || glossy) {
            s.pdf = 0.0;
            s.weight = 0.0;
            if (glossy) {
                vec3 uGlossy = vec3(u.xy, (u.z - pBase - pDelta) / (1.0 - pBase - pDelta));
                if (!sampleGlassGlossy(m, n, toViewer, media, uGlossy, s.direction, s.lobe)) return s;
            } else {
                vec3 t, b;
                orthonormalBasis(n, t, b);
                s.direction = localToWorld(sampleCosineHemisphere(u.xy), t, b, n);
                s.lobe = kLobeDiffuse;
            }
            s.pdf = glassNonDeltaPdf(m, n, toViewer, s.direction, media, pBase, pCoherent);
            s.weight = s.pdf > 0.0 ? nonDeltaResponse(m, n, toViewer, s.direction, vec4(heroLambda_nm)).x / s.pdf : 0.0;
            return s;
        }
        float uDelta = (u.z - pBase) / pDelta;
        vec3 refracted = refract(-toViewer, n, media.x / media.y);
        bool totalInternal = dot(refracted, refracted) == 0.0;
        float reflectance = totalInternal ? 1.0 : fresnelReflectanceUnpolarized(cosView, media.x, vec2(media.y, 0.0));
        // Under total internal reflection the mirror is the only lobe (probability 1).
        float pReflect = reflectProbability(reflectance);
        // With dispersion, the refracted direction belongs to the hero alone, and so does
        // a total internal reflection (other wavelengths could refract there).
        uint dispersive = m.dispersion > 0.0 ? kVertexDispersive : 0u;
        if (uDelta < pReflect) {
            s.direction = mirror;
            s.pdf = pReflect * pDelta;
            s.lobe = kLobeSpecularReflection | kVertexDelta | (totalInternal ? dispersive : 0u);
            s.weight = reflectance * glassReflectionCoherence(m, media, cosView, cosView, heroLambda_nm) / s.pdf;
        } else {
            s.direction = refracted;
            s.pdf = (1.0 - pReflect) * pDelta;
            s.lobe = kLobeSpecularTransmission | kVertexDelta | dispersive;
            s.weight = (1.0 - reflectance) * glassTransmittance(m, heroLambda_nm) *
                       glassTransmissionCoherence(m, media, cosView, abs(dot(n, refracted)), heroLambda_nm) / s.pdf;
        }
        return s;
    }
    vec3 p = lobeProbabilities(m, cosView, heroLambda_nm);
    if (u.z < p.x) {
        s.direction = mirror;
        s.pdf = p.x;
        s.lobe = kLobeSpecularReflection | kVertexDelta;
        s.weight = interfaceReflectance(m, cosView, heroLambda_nm) * mirrorFraction(m, cosView, cosView, heroLambda_nm) / p.x;
        return s;
    }
    vec3 t, b;
    orthonormalBasis(n, t, b);
    vec2 uv = u.xy;
    if (u.z < p.x + p.y) {
        vec3 local = vec3(dot(toViewer, t), dot(toViewer, b), cosView);
        vec3 h = localToWorld(ggxSampleVisibleNormal(normalize(local), m.alpha, uv), t, b, n);
        s.direction = reflect(-toViewer, h);
        s.lobe = kLobeGlossyReflection;
    } else {
        s.direction = localToWorld(sampleCosineHemisphere(uv), t, b, n);
        s.lobe = kLobeDiffuse;
    }
    s.pdf = nonDeltaPdf(m, p, n, toViewer, s.direction);  // this p, not computed again
    s.weight = s.pdf > 0.0 ? nonDeltaResponse(m, n, toViewer, s.direction, vec4(heroLambda_nm)).x / s.pdf : 0.0;
    return s;
}

// The glossy lobe on a beam arriving along beam.frame.direction, toward toViewer: each
// microfacet reflects with the interface's Mueller matrix at the half vector, in the s/p
// frame of the plane through both directions, scaled by D G2 / (4 cos θ_view) and the
// incoherent share 1 − α_c. The beam is left in the outgoing direction with tangent
// `outTangent`; its coherence is the caller's.
void applyGlossyStokes(inout Beam beam, PltMaterial m, vec3 n, vec3 toViewer, vec4 lambda_nm, float scale,
                       vec3 outTangent) {
    vec3 incoming = beam.frame.direction;
    vec3 toLight = -incoming;
    float lobe = glossyFactor(m, n, toViewer, toLight) * scale;
    vec3 h = normalize(toLight + toViewer);
    float cosH = max(dot(toLight, h), 1e-4);
    float cosLight = dot(n, toLight);
    float cosView = dot(n, toViewer);
    vec3 s = fresnelSDirection(h, incoming);
    beamRotateTo(beam, fresnelPDirection(s, incoming));
    mat4 mm[4];
    [[dont_unroll]] for (uint i = 0u; i < 4u; ++i) {
        float mu = hasFilm(m) ? thinFilmMutualCoherence(sFirstCoherence(beam), lambda_nm[i], cosH, 1.0, m.filmIor,
                                                        m.filmThickness_nm)
                              : 1.0;
        mm[i] = interfaceReflection(m, cosH, lambda_nm[i], mu) *
                (lobe * (1.0 - mirrorFraction(m, cosLight, cosView, lambda_nm[i])));
    }
    beamApply(beam, mm[0], mm[1], mm[2], mm[3]);
    beam.frame = BeamFrame(toViewer, fresnelPDirection(s, toViewer));
    beamRotateTo(beam, outTangent);
}

// The non-delta lobes (diffuse base and glossy interface) applied to a beam arriving
// along beam.frame.direction and leaving along toViewer: f · |cos θ_light| per
// wavelength, divided by `pdf` (the density the path chose this direction with, or the
// light's for NEE). The diffuse part leaves unpolarized, the glossy part polarized; the
// coherence is deformed by the rough scatter in the s/p frame of the scattering plane
// (lib/coherence.glsl roughScatter).
void applyNonDelta(inout Beam beam, PltMaterial m, vec3 n, vec3 toViewer, vec4 lambda_nm, float pdf) {
    vec3 toLight = -beam.frame.direction;
    float cosLight = max(dot(n, toLight), 0.0);
    float cosView = max(dot(n, toViewer), 0.0);
    float invPdf = 1.0 / max(pdf, 1e-20);
    vec4 diffuse = hasDiffuseBase(m) ? beamIntensity(beam) * diffuseFactor(m, cosLight, cosView, lambda_nm) * invPdf
                                     : vec4(0.0);
    vec3 s = fresnelSDirection(n, toViewer);
    beamRotateTo(beam, s);  // old direction; only D needs the s axis here
    Coherence c = roughScatter(beam.coherence, cosView);
    bool glassGlossy = hasGlassGlossy(m);
    if (glassGlossy || (hasGlossyLobe(m) && cosLight > 0.0)) {
        if (glassGlossy) applyGlassGlossyStokes(beam, m, n, toViewer, lambda_nm, invPdf, s);
        else applyGlossyStokes(beam, m, n, toViewer, lambda_nm, invPdf, s);
        for (uint i = 0u; i < 4u; ++i) beam.stokes[i].x += diffuse[i];
        beam.coherence = c;
    } else {
        beam = sourceBeam(diffuse, toViewer, c);
        beam.frame.tangent = transverseTangent(toViewer, s);
    }
}

// A delta lobe (mirror reflection or refraction) with selection probability `probability`.
// n faces the viewer (the outgoing side); viewerInFront as for sampleLobe.
void applySpecular(inout Beam beam, PltMaterial m, vec3 n, vec3 outgoing, uint lobe, bool viewerInFront,
                   vec4 lambda_nm, float probability) {
    uint lobeKind = lobe & 0xffu;
    vec3 incoming = beam.frame.direction;
    // The light arrives from the viewer's side for reflection, from the far side for
    // refraction; the Fresnel normal faces the light.
    bool transmits = lobeTransmits(lobe);
    vec3 nLight = transmits ? -n : n;
    float cosIn = max(dot(nLight, -incoming), 1e-4);
    vec3 s = fresnelSDirection(nLight, incoming);
    BeamFrame inFrame = BeamFrame(incoming, fresnelPDirection(s, incoming));
    beamRotateTo(beam, inFrame.tangent);
    BeamFrame outFrame = BeamFrame(outgoing, fresnelPDirection(s, outgoing));
    bool gratingOrder = sceneHas(kSceneFeatureGrating) && (lobeKind == kLobeGratingOrder || lobeKind == kLobeGratingTransmission);
    int order = int((lobe >> 8) & 0xffu) - 128;
    mat4 mm[4];
    [[dont_unroll]] for (uint i = 0u; i < 4u; ++i) {
        vec2 media = glassMedia(m, viewerInFront, lambda_nm[i]);  // (viewer side, far side)
        // A grating order m carries weight w·η'_m (+ (1 − w) for m = 0), w the beam's
        // coherence across one period (lib/grating.glsl).
        float orderWeight = 1.0;
        if (gratingOrder) {
            float w = gratingCoherenceWeight(beam.coherence, lambda_nm[i], m.grating.pitch_um, m.gratingVector, inFrame);
            // Forward, a transmitted order goes from the far side into the viewer's.
            vec2 indices = gratingOrderMedia(m, media, transmits);
            float weights[kGratingSlots];
            gratingOrderWeights(m.grating, incoming, n, m.gratingVector, lambda_nm[i], transmits ? indices.y : indices.x,
                                indices.x, transmits, w, weights);
            orderWeight = weights[order + kGratingMaxOrder];
        }
        if (transmits) {
            // From the far side into the viewer's side; radiance scales by (n_t / n_i)^2.
            // Rough glass keeps its coherent fraction here (1 for smooth surfaces).
            float ratio = media.x / media.y;
            float coherentShare = glassTransmissionCoherence(m, media, dot(n, outgoing), cosIn, lambda_nm[i]);
            float tint = isGlass(m) ? glassTransmittance(m, lambda_nm[i]) : 1.0;
            mm[i] = fresnelTransmissionMueller(cosIn, media.y, vec2(media.x, 0.0)) *
                    (ratio * ratio * orderWeight * coherentShare * tint);
        } else if (isGlass(m) || m.gratingTransmits) {
            mm[i] = fresnelReflectionMueller(cosIn, media.x, vec2(media.y, 0.0)) *
                    (orderWeight * glassReflectionCoherence(m, media, cosIn, cosIn, lambda_nm[i]));
        } else {
            float mu = hasFilm(m)
                           ? thinFilmMutualCoherence(sFirstCoherence(beam), lambda_nm[i], cosIn, 1.0, m.filmIor,
                                                     m.filmThickness_nm)
                           : 1.0;
            mm[i] = interfaceReflection(m, cosIn, lambda_nm[i], mu) *
                    (orderWeight * mirrorFraction(m, cosIn, cosIn, lambda_nm[i]));
        }
    }
    beamApply(beam, mm[0], mm[1], mm[2], mm[3]);
    beamScale(beam, vec4(1.0 / max(probability, 1e-20)));
    beam.coherence = transferCoherence(beam.coherence, inFrame, outFrame, nLight);
    beam.frame = outFrame;
}

// Emitted radiance spectrum leaving the front face (geometric normal side) toward `toViewer`.
vec4 emittedRadiance(PltMaterial m, SurfacePoint p, vec3 toViewer, vec4 lambda_nm) {
    if (m.emission.w <= 0.0 || dot(p.geometricNormal, toViewer) <= 0.0) return vec4(0.0);
    return emissionSpectrum4(m.emission, lambda_nm);
}
#endif
