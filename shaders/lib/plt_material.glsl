// Materials for the PLT passes (issue #3), first version: what a glTF material becomes,
// how the sample pass picks a lobe at the hero wavelength, and the Mueller operator the
// solve pass applies to a beam for a given lobe (docs/physics.md "Materials").
//
//   diffuse    metallic < 0.5, roughness >= kSmoothRoughness, no film: Lambertian,
//              depolarizing, reflectance = the uplifted base colour.
//   coated     metallic < 0.5 and (roughness < kSmoothRoughness or a thin film): a
//              smooth dielectric interface (KHR_materials_ior), optionally carrying a
//              thin film (KHR_materials_iridescence), over the Lambertian base.
//   conductor  metallic >= 0.5: smooth conductor, complex index from the base colour,
//              or of a named metal in the extras ({"huygens": {"metal": "gold"}}).
//   glass      KHR_materials_transmission > 0: smooth dielectric, reflect or refract.
//   grating    a 1D grating in the material's extras, on the conductor or dielectric
//              interface above: reflected orders (dispersive delta lobes).
// Not yet: GGX glossy lobes (rough specular is treated as smooth or diffuse by the
// kSmoothRoughness threshold), transmission orders, textured roughness/metallic.
#ifndef HUYGENS_PLT_MATERIAL_GLSL
#define HUYGENS_PLT_MATERIAL_GLSL
#include "lib/beam.glsl"
#include "lib/fresnel.glsl"
#include "lib/grating.glsl"
#include "lib/metals.glsl"
#include "lib/sampling.glsl"
#include "lib/scene_buffers.glsl"
#include "lib/spectrum.glsl"
#include "lib/surface.glsl"
#include "lib/textures.glsl"
#include "lib/thin_film.glsl"
#include "shared/plt_layout.h"

const uint kMaterialDiffuse = 0u;
const uint kMaterialCoated = 1u;
const uint kMaterialConductor = 2u;
const uint kMaterialGlass = 3u;
const uint kMaterialGrating = 4u;
const float kSmoothRoughness = 0.2;
const float kInvPi = 0.31830988618;

struct PltMaterial {
    uint kind;
    vec3 reflectance;      // sigmoid coefficients of the base colour
    float textureScale;    // luminance ratio of the base colour texture (1 without one)
    vec3 baseColor;        // linear RGB factor x texture (conductor index mapping)
    float ior;
    float filmFactor;
    float filmIor;
    float filmThickness_nm;
    vec4 emission;         // lib/spectrum.glsl emissionSpectrum coefficients; w = 0: none
    bool conductorBase;    // grating: on a conductor (else on the dielectric)
    uint metal;            // named metal (extras) or kInvalidIndex: the base-colour mapping
    GpuGrating grating;
    vec3 gratingVector;    // ĝ in world space
};

PltMaterial pltMaterial(SurfacePoint p) {
    GpuMaterial g = materials[p.material];
    GpuMaterialSpectrum spectrum = materialSpectra[p.material];
    PltMaterial m;
    vec4 base = g.baseColor;
    m.textureScale = 1.0;
    if (g.baseColorTexture != kInvalidIndex) {
        // Textures modulate the uplifted factor by their luminance: colour detail from
        // textures is not uplifted per texel yet.
        vec4 texel = sampleTexture(g.baseColorTexture, p.uv, true);
        base *= texel;
        m.textureScale = dot(texel.rgb, vec3(0.2126, 0.7152, 0.0722));
    }
    m.baseColor = base.rgb;
    m.reflectance = spectrum.reflectance;
    m.ior = g.ior;
    m.filmFactor = g.filmFactor;
    m.filmIor = g.filmIor;
    m.filmThickness_nm = g.filmThicknessMax_nm;  // no thickness texture yet: glTF's maximum
    m.emission = spectrum.emission;
    m.grating = materialGratings[p.material];
    m.conductorBase = g.metallic >= 0.5;
    m.metal = g.metal;
    // The grating vector at orientation 0 is world +x projected onto the surface (+z where
    // the surface faces ±x): the same on every triangle of a plate, whatever its meshing.
    // (UV tangents would let textures orient it; we load no tangents yet.)
    vec3 axis = abs(p.shadingNormal.x) < 0.9 ? vec3(1.0, 0.0, 0.0) : vec3(0.0, 0.0, 1.0);
    m.gratingVector = gratingVector(p.shadingNormal, axis, m.grating.orientation_rad);
    if (m.grating.profile != kGratingProfileNone) m.kind = kMaterialGrating;
    else if (g.transmission > 0.0) m.kind = kMaterialGlass;
    else if (g.metallic >= 0.5) m.kind = kMaterialConductor;
    else if (g.roughness < kSmoothRoughness || g.filmFactor > 0.0) m.kind = kMaterialCoated;
    else m.kind = kMaterialDiffuse;
    return m;
}

vec4 diffuseReflectance(PltMaterial m, vec4 lambda_nm) {
    return min(sigmoidPolynomial4(m.reflectance, lambda_nm) * m.textureScale, vec4(1.0));
}

// The interface's Mueller matrix for reflection at cosTheta (beam in the Fresnel frame),
// with the film blended in by its factor. mu: the film's mutual coherence.
mat4 interfaceReflection(PltMaterial m, float cosTheta, float lambda_nm, float mu) {
    if (m.kind == kMaterialConductor || (m.kind == kMaterialGrating && m.conductorBase)) {
        vec2 index = m.metal != kInvalidIndex ? metalIndex(m.metal, lambda_nm)
                                              : conductorIndexFromBaseColor(m.baseColor, lambda_nm);
        return fresnelReflectionMueller(cosTheta, 1.0, index);
    }
    mat4 bare = fresnelReflectionMueller(cosTheta, 1.0, vec2(m.ior, 0.0));
    if (m.filmFactor <= 0.0) return bare;
    mat4 film = thinFilmReflectionMueller(cosTheta, 1.0, m.filmIor, vec2(m.ior, 0.0), m.filmThickness_nm, lambda_nm, mu);
    return bare * (1.0 - m.filmFactor) + film * m.filmFactor;
}

// Unpolarized reflectance at the hero wavelength: lobe selection in the sample pass
// (a coherent film is assumed; only the variance depends on it).
float heroReflectance(PltMaterial m, float cosTheta, float lambda_nm) {
    return interfaceReflection(m, cosTheta, lambda_nm, 1.0)[0][0];
}

// Probability of the specular lobe of a coated surface: its share of the expected
// reflected energy at the hero wavelength, kept away from 0 and 1.
float coatedSpecularProbability(PltMaterial m, float cosTheta, float lambda_nm) {
    float specular = heroReflectance(m, cosTheta, lambda_nm);
    float diffuse = (1.0 - specular) * sigmoidPolynomial(m.reflectance, lambda_nm) * m.textureScale;
    return clamp(specular / max(specular + diffuse, 1e-6), 0.05, 0.95);
}

// Refractive indices on the viewer's side and on the far side of a glass surface:
// the geometric front face looks into air.
vec2 glassMedia(PltMaterial m, bool viewerInFront) { return viewerInFront ? vec2(1.0, m.ior) : vec2(m.ior, 1.0); }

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
    if (m.kind == kMaterialConductor) {
        s.direction = mirror;
        s.pdf = 1.0;
        s.lobe = kLobeSpecularReflection | kVertexDelta;
        s.weight = heroReflectance(m, cosView, heroLambda_nm);
        return s;
    }
    if (m.kind == kMaterialGrating) {
        // Orders at the hero wavelength, chosen by the profile's efficiencies (the beam's
        // coherence is unknown here: the solve pass weights the order with it).
        float weights[kGratingSlots];
        gratingReflectionWeights(m.grating, -toViewer, n, m.gratingVector, heroLambda_nm, 1.0, 1.0, weights);
        float pmf;
        int order = sampleGratingOrder(weights, u.z, pmf);
        vec3 outgoing;
        if (!gratingReflectedOrder(-toViewer, n, m.gratingVector, order, heroLambda_nm, m.grating.pitch_um, 1.0, outgoing))
            outgoing = mirror;
        s.direction = outgoing;
        s.pdf = pmf;
        s.lobe = kLobeGratingOrder | kVertexDelta | (uint(order + 128) << 8) | (order != 0 ? kVertexDispersive : 0u);
        s.weight = heroReflectance(m, cosView, heroLambda_nm);
        return s;
    }
    if (m.kind == kMaterialGlass) {
        vec2 media = glassMedia(m, viewerInFront);
        float reflectance = fresnelReflectanceUnpolarized(cosView, media.x, vec2(media.y, 0.0));
        float pReflect = clamp(reflectance, 0.02, 0.98);
        if (u.z < pReflect) {
            s.direction = mirror;
            s.pdf = pReflect;
            s.lobe = kLobeSpecularReflection | kVertexDelta;
            s.weight = reflectance / pReflect;
        } else {
            s.direction = refract(-toViewer, n, media.x / media.y);
            if (dot(s.direction, s.direction) == 0.0) {  // total internal reflection
                s.direction = mirror;
                s.pdf = 1.0 - pReflect;
                s.lobe = kLobeSpecularReflection | kVertexDelta;
                s.weight = 1.0 / (1.0 - pReflect);
                return s;
            }
            s.pdf = 1.0 - pReflect;
            s.lobe = kLobeSpecularTransmission | kVertexDelta;
            s.weight = (1.0 - reflectance) / (1.0 - pReflect);
        }
        return s;
    }
    float pSpecular = m.kind == kMaterialCoated ? coatedSpecularProbability(m, cosView, heroLambda_nm) : 0.0;
    if (u.z < pSpecular) {
        s.direction = mirror;
        s.pdf = pSpecular;
        s.lobe = kLobeSpecularReflection | kVertexDelta;
        s.weight = heroReflectance(m, cosView, heroLambda_nm) / pSpecular;
        return s;
    }
    vec3 t, b;
    orthonormalBasis(n, t, b);
    vec3 local = sampleCosineHemisphere(u.xy);
    s.direction = localToWorld(local, t, b, n);
    s.pdf = (1.0 - pSpecular) * cosineHemispherePdf(local.z);
    s.lobe = kLobeDiffuse;
    s.weight = sigmoidPolynomial(m.reflectance, heroLambda_nm) * m.textureScale / (1.0 - pSpecular);
    return s;
}

bool hasDiffuseLobe(PltMaterial m) { return m.kind == kMaterialDiffuse || m.kind == kMaterialCoated; }

// Solid-angle pdf of sampling `toLight` as the diffuse lobe (what NEE's MIS compares with).
float diffuseLobePdf(PltMaterial m, vec3 n, vec3 toViewer, vec3 toLight, float heroLambda_nm) {
    if (!hasDiffuseLobe(m)) return 0.0;
    float pSpecular = m.kind == kMaterialCoated
                          ? coatedSpecularProbability(m, max(dot(n, toViewer), 1e-4), heroLambda_nm) : 0.0;
    return (1.0 - pSpecular) * cosineHemispherePdf(dot(n, toLight));
}


// The diffuse lobe applied to a beam arriving along beam.frame.direction and leaving
// along toViewer: f · |cos θ_light| per wavelength, divided by `pdf` (the probability
// density the path chose this direction with, or the light's for NEE), depolarized. A
// coated base sees light that crossed the interface twice: (1 − R_in)(1 − R_out).
void applyDiffuse(inout Beam beam, PltMaterial m, vec3 n, vec3 toViewer, vec4 lambda_nm, float pdf) {
    vec3 toLight = -beam.frame.direction;
    float cosLight = max(dot(n, toLight), 0.0);
    float cosView = max(dot(n, toViewer), 0.0);
    vec4 factor = diffuseReflectance(m, lambda_nm) * (kInvPi * cosLight / max(pdf, 1e-20));
    if (m.kind == kMaterialCoated) {
        for (uint i = 0u; i < 4u; ++i)
            factor[i] *= (1.0 - interfaceReflection(m, max(cosLight, 1e-4), lambda_nm[i], 0.0)[0][0]) *
                         (1.0 - interfaceReflection(m, max(cosView, 1e-4), lambda_nm[i], 0.0)[0][0]);
    }
    vec4 intensity = beamIntensity(beam) * factor;
    // The outgoing beam: unpolarized, with its coherence deformed by the rough scatter
    // in the s/p frame of the scattering plane (lib/coherence.glsl roughScatter).
    vec3 s = fresnelSDirection(n, toViewer);
    beamRotateTo(beam, s);  // old direction; only D needs the s axis here
    Coherence c = roughScatter(beam.coherence, cosView);
    beam = sourceBeam(intensity, toViewer, c);
    beam.frame.tangent = transverseTangent(toViewer, s);
}

// A delta lobe (mirror reflection or refraction) with selection probability `probability`.
// n faces the viewer (the outgoing side); viewerInFront as for sampleLobe.
void applySpecular(inout Beam beam, PltMaterial m, vec3 n, vec3 outgoing, uint lobe, bool viewerInFront,
                   vec4 lambda_nm, float probability) {
    uint lobeKind = lobe & 0xffu;
    vec3 incoming = beam.frame.direction;
    // The light arrives from the viewer's side for reflection, from the far side for
    // refraction; the Fresnel normal faces the light.
    vec3 nLight = lobeKind == kLobeSpecularTransmission ? -n : n;
    float cosIn = max(dot(nLight, -incoming), 1e-4);
    vec2 media = glassMedia(m, viewerInFront);  // (viewer side, far side)
    vec3 s = fresnelSDirection(nLight, incoming);
    BeamFrame inFrame = BeamFrame(incoming, fresnelPDirection(s, incoming));
    beamRotateTo(beam, inFrame.tangent);
    BeamFrame outFrame = BeamFrame(outgoing, fresnelPDirection(s, outgoing));
    // A grating order m carries weight w·η'_m (+ (1 − w) for m = 0), w the beam's
    // coherence across one period (lib/grating.glsl).
    float orderWeight[4] = float[4](1.0, 1.0, 1.0, 1.0);
    if (lobeKind == kLobeGratingOrder) {
        int order = int((lobe >> 8) & 0xffu) - 128;
        for (uint i = 0u; i < 4u; ++i) {
            float w = gratingCoherenceWeight(beam.coherence, lambda_nm[i], m.grating.pitch_um, m.gratingVector, inFrame);
            float weights[kGratingSlots];
            gratingReflectionWeights(m.grating, incoming, n, m.gratingVector, lambda_nm[i], 1.0, w, weights);
            orderWeight[i] = weights[order + kGratingMaxOrder];
        }
    }
    mat4 mm[4];
    for (uint i = 0u; i < 4u; ++i) {
        if (lobeKind == kLobeSpecularTransmission) {
            // From the far side into the viewer's side; radiance scales by (n_t / n_i)^2.
            float ratio = media.x / media.y;
            mm[i] = fresnelTransmissionMueller(cosIn, media.y, vec2(media.x, 0.0)) * (ratio * ratio);
        } else if (m.kind == kMaterialGlass) {
            mm[i] = fresnelReflectionMueller(cosIn, media.x, vec2(media.y, 0.0));
        } else {
            float mu = m.filmFactor > 0.0
                           ? thinFilmMutualCoherence(sFirstCoherence(beam), lambda_nm[i], cosIn, 1.0, m.filmIor,
                                                     m.filmThickness_nm)
                           : 1.0;
            mm[i] = interfaceReflection(m, cosIn, lambda_nm[i], mu) * orderWeight[i];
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
