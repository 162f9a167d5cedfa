// Light reaching a path vertex from the lights — next-event estimation: a light chosen,
// a point on it, the shadow ray, the MIS weight against the vertex's lobes — and x1's own
// direct light (its emission and NEE, measured at several wavelength sets). Shared by
// the solve pass (NEE at every vertex) and the plt sample pass (x1's direct light).
// The including pass declares `frame`, `gbuffer`, `tile` and `stats` and sets
// `wavelengths` and `sampleWavelengthsU` (the pixel's path wavelengths) before it calls
// anything here.
#ifndef HUYGENS_VERTEX_LIGHT_GLSL
#define HUYGENS_VERTEX_LIGHT_GLSL
#include "lib/camera.glsl"
#include "lib/detector.glsl"
#include "lib/plt_path.glsl"
#include "lib/punctual_lights.glsl"
#include "lib/reservoir.glsl"

WavelengthSample wavelengths;
float sampleWavelengthsU;  // the uniform the wavelengths came from (stored with samples)

// Everything the carry needs of each recorded vertex, read once: on lavapipe buffer loads
// are the expensive part, and the carry revisits vertices O(count²) times.
struct VertexData {
    vec3 position;
    vec3 normal;       // shading normal on the viewer's side
    vec3 side;         // geometric normal on the viewer's side
    vec3 toViewer;     // toward the previous vertex (or the camera)
    bool viewerInFront;
    uint triangle;
    uint lobe;
    float pdf;         // recorded pdf x survival
    PltMaterial material;
    MaterialLobeChoice lobes;  // the hero's, as the sample pass drew with it: every pdf here
    SurfacePoint surface;
};

// The vertex at surface point p seen along toViewer: material m (pltMaterial(p); its
// viewerInFront is set here), the lobe choice, and the recorded lobe and pdf.
VertexData vertexData(SurfacePoint p, vec3 toViewer, PltMaterial m, MaterialLobeChoice lobes, uint lobe, float pdf) {
    VertexData d;
    d.position = p.position;
    d.toViewer = toViewer;
    d.viewerInFront = dot(p.geometricNormal, toViewer) > 0.0;
    d.normal = d.viewerInFront ? p.shadingNormal : -p.shadingNormal;
    d.side = d.viewerInFront ? p.geometricNormal : -p.geometricNormal;
    d.triangle = p.triangle;
    d.lobe = lobe;
    d.pdf = pdf;
    d.material = m;
    d.material.viewerInFront = d.viewerInFront;
    d.lobes = lobes;
    d.surface = p;
    return d;
}

// NEE picks one of: the area lights (choice 0), each punctual light, the environment
// (the last choice), uniformly.
#define hasAreaLights() (sceneHas(kSceneFeatureAreaLights) && tile.emissiveCount > 0u)
#define punctualLightCount() (sceneHas(kSceneFeaturePunctualLights) ? tile.lightCount : 0u)
uint lightChoices() { return (hasAreaLights() ? 1u : 0u) + punctualLightCount() + (hasEnvironment() ? 1u : 0u); }
float areaLightShare() { return hasAreaLights() ? 1.0 / float(lightChoices()) : 0.0; }
float environmentShare() { return hasEnvironment() ? 1.0 / float(lightChoices()) : 0.0; }

// One light sample for vertex i: the beam arriving at i (unscattered, not divided by any
// pdf), where it comes from, and how likely NEE was to pick it.
struct LightSample {
    Beam beam;
    vec3 point;      // light point, light position, or (directional) the direction to it
    vec3 normal;     // area lights: the light's geometric normal
    uint kind;       // kSampleSurface, kSamplePointLight, kSampleDirectional
    uint light;      // punctual light index, or kEnvironmentLight
    uint emitter;    // area lights: the emissive triangle (GPU order)
    float pdf;       // solid angle (area lights) or the choice probability (punctual)
    vec3 toLight;
    vec4 emission;   // the source's spectrum as lightSampleSpectrum gives it (falloff in w)
};

// Whether a vertex's non-delta lobes reach toLight: the viewer's side, and through rough
// glass the far side too.
bool lightSideReachable(VertexData x, vec3 toLight) {
    return dot(toLight, x.side) > 0.0 || hasGlassGlossy(x.material);
}

// A point on the area lights: a triangle by power (the alias table, u.x), then uniformly
// on it (u.yz). pdfArea: the probability per unit area of that point.
SurfacePoint sampleAreaLightPoint(vec3 u, out float pdfArea) {
    float uRemapped;
    uint slot = aliasTableSlot(u.x, tile.emissiveCount, uRemapped);
    GpuEmissiveTriangle entry = emissiveTriangles[aliasTableChoose(emissiveTriangles[slot], slot, uRemapped)];
    vec3 bary = sampleTriangleBarycentrics(u.yz);
    pdfArea = entry.pdf / triangleArea(entry.triangle);
    return surfaceAt(entry.triangle, bary.yz);
}
vec3 areaLightDraws(inout RandomStream rng) {
    vec3 u;
    u.x = nextRandom(rng);
    u.y = nextRandom(rng);
    u.z = nextRandom(rng);
    return u;
}

// Which light NEE's uniform `u` picks (of lightChoices()), and what kind of light that is
// (macros: a scene's absent lights compile out, lib/scene_features.glsl).
uint lightChoice(float u, uint choices) { return min(uint(u * float(choices)), choices - 1u); }
#define choosesEnvironment(choice, choices) (hasEnvironment() && (choice) == (choices) - 1u)
// (where the environment was not chosen)
#define choosesAreaLights(choice) (hasAreaLights() && ((choice) == 0u || !sceneHas(kSceneFeaturePunctualLights)))

// The uniforms of one light sample from vertex x, drawn from the light stream in the order
// sampleLight takes them: the choice of light, then the environment's four or an area
// light's three (a punctual light takes none; a vertex without non-delta lobes none at
// all). The plt solve's paths part draws x1's to leave them to its at-x1 part.
struct LightDraws {
    float choice;
    vec4 u;
};
LightDraws drawLight(bool nonDeltaLobe, inout RandomStream rng) {
    uint choices = lightChoices();
    if (choices == 0u || !nonDeltaLobe) return LightDraws(0.0, vec4(0.0));
    LightDraws d = LightDraws(nextRandom(rng), vec4(0.0));
    uint choice = lightChoice(d.choice, choices);
    if (choosesEnvironment(choice, choices))
        d.u = vec4(nextRandom(rng), nextRandom(rng), nextRandom(rng), nextRandom(rng));
    else if (choosesAreaLights(choice))
        d.u.xyz = areaLightDraws(rng);
    return d;
}

// A shadow ray that a light event still has to pass: the light trips' NEE and grating
// connections leave theirs to one traversal (traceAny is a lot of code for lavapipe).
struct ShadowRay {
    Ray ray;
    float length_m;
};
// Whether nothing blocks it.
bool shadowRayClear(ShadowRay shadow) {
    bool truncated;
    bool blocked = traceAny(shadow.ray, shadow.length_m, truncated);
    if (truncated) atomicAdd(stats.truncatedRays, 1u);
    return !blocked;
}

// x: the vertex (each caller reads it once: pathVertex is a select over every slot).
// The light sample is found once `shadow` is clear too.
bool sampleLightBeforeShadow(VertexData x, inout RandomStream rng, out LightSample ls, out ShadowRay shadow) {
    LightDraws draws = drawLight(hasNonDeltaLobe(x.material), rng);
    uint choices = lightChoices();
    if (choices == 0u || !hasNonDeltaLobe(x.material)) return false;
    vec3 position = x.position;
    vec3 side = x.side;
    uint choice = lightChoice(draws.choice, choices);
    float lightDistance;
    float pdfDirection = 0.0;  // the environment's
    // Without punctual lights the choice is always the area lights or the environment
    // (the other side of the branch compiles out).
    if (choosesEnvironment(choice, choices)) {
        ls.toLight = sampleEnvironment(draws.u, pdfDirection);
        if (!(pdfDirection > 0.0) || !lightSideReachable(x, ls.toLight)) return false;
        ls.pdf = environmentShare() * pdfDirection;
        ls.emission = environmentEmission(ls.toLight);
        lightDistance = 1e30;
        ls.point = ls.toLight;
        ls.normal = vec3(0.0);
        ls.kind = kSampleDirectional;
        ls.light = kEnvironmentLight;
    } else if (choosesAreaLights(choice)) {
        float pdfArea;
        SurfacePoint light = sampleAreaLightPoint(draws.u.xyz, pdfArea);
        ls.toLight = light.position - position;
        lightDistance = length(ls.toLight);
        ls.toLight /= lightDistance;
        float cosLight = dot(light.geometricNormal, -ls.toLight);
        if (cosLight <= 0.0 || !lightSideReachable(x, ls.toLight)) return false;
        ls.pdf = areaLightShare() * areaToSolidAnglePdf(pdfArea, lightDistance, cosLight);
        ls.emission = surfaceEmission(light.material, light.texCoords);  // front face: cosLight > 0
        ls.point = light.position;
        ls.normal = light.geometricNormal;
        ls.emitter = light.triangle;
        ls.kind = kSampleSurface;
    } else if (sceneHas(kSceneFeaturePunctualLights)) {
        ls.light = choice - (hasAreaLights() ? 1u : 0u);
        GpuPunctualLight l = punctualLights[ls.light];
        float intensity = 1.0;
        if (l.type == kPunctualDirectional) {  // irradiance, from infinitely far
            ls.toLight = -normalize(l.direction);
            lightDistance = 1e30;
            ls.point = ls.toLight;
            ls.kind = kSampleDirectional;
        } else {
            ls.toLight = normalize(l.position - position);
            lightDistance = distance(l.position, position);
            intensity = punctualFalloff(l, position);
            ls.point = l.position;
            ls.kind = kSamplePointLight;
        }
        if (!lightSideReachable(x, ls.toLight) || intensity <= 0.0 || l.spectrumScale <= 0.0) return false;
        ls.pdf = 1.0 / float(choices);
        ls.emission = vec4(l.spectrum, l.spectrumScale * intensity);
        ls.normal = vec3(0.0);
    } else {
        return false;  // no light of any kind: never reached (choices == 0 above)
    }
    if (ls.emission.w <= 0.0) return false;
    vec4 value = emissionSpectrum4(ls.emission, wavelengths.lambda_nm);
    if (all(equal(value, vec4(0.0)))) return false;
    // Aim the shadow ray from the lifted origin at the light point itself: aiming it
    // along toLight would reach the light's own plane early by offset / cos θ_light.
    shadow.ray.origin = offsetRayOrigin(position, dot(ls.toLight, side) > 0.0 ? side : -side);
    shadow.length_m = 1.0 / 0.0;
    shadow.ray.direction = ls.toLight;
    if (lightDistance < 1e29) {
        vec3 segment = position + ls.toLight * lightDistance - shadow.ray.origin;
        shadow.length_m = length(segment);
        shadow.ray.direction = segment / shadow.length_m;
        shadow.length_m *= 1.0 - 1e-4;
    }
    ls.beam = sourceBeam(value, -ls.toLight, lightSourceCoherence(ls.kind, ls.light, ls.emitter, pdfDirection));
    beamPropagate(ls.beam, lightDistance < 1e29 ? lightDistance : 0.0);
    return true;
}
bool sampleLight(VertexData x, inout RandomStream rng, out LightSample ls) {
    ShadowRay shadow;
    return sampleLightBeforeShadow(x, rng, ls, shadow) && shadowRayClear(shadow);
}

// The density of x's non-delta lobes sampling toward a light sample: 0 toward punctual
// and directional lights, which no ray can hit, and at the vertex --max-depth ends a path
// at (`lastVertex`), where no lobe is sampled.
float lobePdfToward(VertexData x, LightSample ls, bool lastVertex) {
    bool hittable = ls.kind == kSampleSurface || (hasEnvironment() && ls.light == kEnvironmentLight);
    if (lastVertex || !hittable) return 0.0;
    return materialPdf(x.material, x.lobes, x.normal, x.toViewer, ls.toLight, wavelengths.lambda_nm.x);
}

// NEE's weight at vertex x: MIS against x's non-delta lobes having sampled the same
// direction, over the light's pdf (1 / pdf where no lobe competes).
float nextEventWeight(VertexData x, LightSample ls, bool lastVertex) {
    float pdfLobe = lobePdfToward(x, ls, lastVertex);
    float misWeight = pdfLobe > 0.0 ? ls.pdf / (ls.pdf + pdfLobe) : 1.0;
    return misWeight / ls.pdf;
}
// x1 as a reservoir receiver: what the final pass rebuilds from the g-buffer.
Receiver vertexReceiver(VertexData x1) {
    Receiver rc;
    rc.position = x1.position;
    rc.normal = x1.normal;
    rc.side = x1.side;
    rc.toCamera = x1.toViewer;
    rc.material = x1.surface.material;
    rc.bsdf = x1.material;
    return rc;
}

// NEE at x1, measured at kLightSampleSpectra wavelength sets, as the final pass measures
// a resampled light sample: plt and the resampling modes treat direct light's colour
// noise alike (docs/resampling.md "Wavelengths").
vec3 directLightAtX1(VertexData x1, LightSample ls) {
    uint invalid = 0u;
    vec3 rgb = measureLightSample(ls.emission, ls.beam, nextEventWeight(x1, ls, tile.maxDepth == 0u), vertexReceiver(x1), sampleWavelengthsU,
                                  straightView(cameraEye(frame, x1.position)), frame.worldFromCamera[0].xyz, tile,
                                  invalid);
    if (invalid > 0u) atomicAdd(stats.invalidBeams, invalid);
    return rgb;
}

// x1's own emission toward the camera (from its front): an untextured emitter's
// spectrum's RGB; a textured one's spectrum, uplifted here per texel, measured at
// kEmissionSpectra wavelength sets.
vec3 emissionAtX1(VertexData x1) {
    SurfacePoint p = x1.surface;
    uint material = p.material;
    Receiver rc = vertexReceiver(x1);
    if (x1.material.emission.w <= 0.0 || dot(p.geometricNormal, rc.toCamera) <= 0.0) return vec3(0.0);
    if (!hasEmissiveTexture(material)) return materialSpectra[material].emissionRgb * unpolarizedDetectorGain(tile);
    uint invalid = 0u;
    vec3 rgb = measureSourceSets(x1.material.emission, 1.0, rc.toCamera,
                                 coherenceFromAreaSource(triangleArea(p.triangle)), false, kEmissionSpectra, rc,
                                 sampleWavelengthsU, straightView(cameraEye(frame, p.position)),
                                 frame.worldFromCamera[0].xyz, tile, invalid);
    if (invalid > 0u) atomicAdd(stats.invalidBeams, invalid);
    return rgb;
}


// The environment where the camera ray left the scene (the g-buffer keeps its direction),
// seen directly: its texel's RGB.
vec3 environmentSeen(uint pixelIndex) {
    return environmentRgb(octDecode(gbuffer[pixelIndex].barycentrics)) * unpolarizedDetectorGain(tile);
}

// x1's direct light, as the plt sample pass measures it: its own emission, and NEE
// measured at kLightSampleSpectra wavelength sets; x1's light sample takes the first
// uniforms of the pixel's light stream (the solve's paths draw past them: drawLight).
vec3 x1DirectLight(VertexData x1, uvec2 pixel) {
    vec3 rgb = emissionAtX1(x1);
    RandomStream rng = lightStream(pixel, tile.sampleIndex, frame.seed);
    LightSample ls;
    if (sampleLight(x1, rng, ls)) rgb += directLightAtX1(x1, ls);
    return rgb;
}
#endif
