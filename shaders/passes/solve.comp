#version 460
// PLT solve pass (forward): for each path recorded by the sample pass, beams are sourced
// at the lights — next-event estimation at every vertex and the emitters the path hit,
// with MIS between the two — and carried vertex by vertex to the detector with the
// materials' Mueller operators. Beams are measured one by one at the detector (never
// summed before it): S0 per wavelength → spectral MIS → linear Rec.709.
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_scalar_block_layout : require
#extension GL_EXT_shader_explicit_arithmetic_types_int64 : require

#define SCENE_BINDING 6
#include "shared/frame_layout.h"
#include "shared/plt_layout.h"
#include "lib/plt_path.glsl"

layout(local_size_x = 8, local_size_y = 8) in;

layout(set = 0, binding = 0, scalar) readonly buffer FrameBuffer { FrameConstants frame; };
layout(set = 0, binding = 1, scalar) readonly buffer GBuffer { GBufferTexel gbuffer[]; };
layout(set = 0, binding = 2, scalar) readonly buffer VertexBuffer { PathVertex vertices[]; };
layout(set = 0, binding = 3, scalar) readonly buffer CountBuffer { uint vertexCounts[]; };
layout(set = 0, binding = 4, scalar) buffer StatsBuffer { FrameStats stats; };
layout(set = 0, binding = 5, scalar) writeonly buffer RadianceBuffer { vec4 radiance[]; };
layout(push_constant, scalar) uniform Push { TilePush tile; };

uint slotBase;
WavelengthSample wavelengths;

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
    SurfacePoint surface;
};
VertexData path[kPathSlots];

vec3 cameraPosition() { return frame.worldFromCamera[3].xyz; }

void loadPath(uint count) {
    vec3 viewer = cameraPosition();
    for (uint i = 0u; i < count; ++i) {
        PathVertex v = vertices[slotBase + i];
        SurfacePoint p = surfaceAt(v.triangle, unpackUnorm2x16(v.barycentrics));
        VertexData d;
        d.position = p.position;
        d.toViewer = normalize(viewer - p.position);
        d.viewerInFront = dot(p.geometricNormal, d.toViewer) > 0.0;
        d.normal = d.viewerInFront ? p.shadingNormal : -p.shadingNormal;
        d.side = d.viewerInFront ? p.geometricNormal : -p.geometricNormal;
        d.triangle = v.triangle;
        d.lobe = v.lobe;
        d.pdf = v.pdf * v.survival;
        d.material = pltMaterial(p);
        d.surface = p;
        path[i] = d;
        viewer = p.position;
    }
}

// The measurement of one beam arriving at the camera: into the camera's frame, through
// the optional polarizer, S0 per wavelength to RGB.
vec3 measure(Beam beam, bool heroOnly) {
    beamRotateTo(beam, frame.worldFromCamera[0].xyz);
    if (tile.polarizer != 0u) {
        mat4 m = muellerLinearPolarizer(tile.polarizerAngle_rad, tile.polarizerStrength);
        beamApply(beam, m, m, m, m);
    }
    // After a dispersive lobe (a grating order) only the hero wavelength has the path's
    // direction: the others are dead and the hero's spectral MIS weight becomes 1.
    vec3 rgb = spectrumToRgb(heroOnly ? collapseToHero(wavelengths) : wavelengths, beamIntensity(beam));
    // One NaN or Inf beam must not poison the pixel (and, later, its neighbours).
    if (!any(isnan(rgb)) && !any(isinf(rgb))) return rgb;
    atomicAdd(stats.invalidBeams, 1u);
    return vec3(0.0);
}

// Scatters a beam (arriving at vertex i from its light side) with the lobe vertex i
// recorded, toward vertex i's viewer.
void scatterRecorded(inout Beam beam, uint i) {
    VertexData d = path[i];
    if ((d.lobe & kVertexDelta) != 0u)
        applySpecular(beam, d.material, d.normal, d.toViewer, d.lobe, d.viewerInFront, wavelengths.lambda_nm, d.pdf);
    else applyDiffuse(beam, d.material, d.normal, d.toViewer, wavelengths.lambda_nm, d.pdf);
}

// Carries a beam that has just reached vertex `from` (scattered there already) down to
// the camera: propagate, scatter at each earlier vertex, measure.
bool dispersive(uint i) { return (path[i].lobe & kVertexDispersive) != 0u; }

vec3 carryToCamera(Beam beam, uint from, bool heroOnly) {
    vec3 position = path[from].position;
    for (uint j = from; j > 0u; --j) {
        vec3 next = path[j - 1u].position;
        beamPropagate(beam, distance(position, next));
        scatterRecorded(beam, j - 1u);
        heroOnly = heroOnly || dispersive(j - 1u);
        position = next;
    }
    beamPropagate(beam, distance(position, cameraPosition()));
    return measure(beam, heroOnly);
}

// How often NEE picks the area lights rather than one punctual light.
float areaLightShare() {
    uint choices = (tile.emissiveCount > 0u ? 1u : 0u) + tile.lightCount;
    return tile.emissiveCount > 0u ? 1.0 / float(choices) : 0.0;
}

// Next-event estimation at vertex i: one light sample, scattered by i's diffuse lobe
// toward its viewer, MIS-weighted against the lobe having sampled the same direction.
vec3 nextEvent(uint i, inout RandomStream rng) {
    uint choices = (tile.emissiveCount > 0u ? 1u : 0u) + tile.lightCount;
    if (choices == 0u) return vec3(0.0);
    PltMaterial m = path[i].material;
    if (!hasDiffuseLobe(m)) return vec3(0.0);
    SurfacePoint p = path[i].surface;
    vec3 toViewer = path[i].toViewer;
    vec3 n = path[i].normal;
    vec3 side = path[i].side;

    uint choice = min(uint(nextRandom(rng) * float(choices)), choices - 1u);
    vec3 toLight;
    float lightDistance;
    vec4 value;  // emitted radiance / (light pdf), per wavelength, MIS applied
    Coherence coherence;
    if (tile.emissiveCount > 0u && choice == 0u) {
        float uRemapped;
        uint slot = aliasTableSlot(nextRandom(rng), tile.emissiveCount, uRemapped);
        GpuEmissiveTriangle entry = emissiveTriangles[aliasTableChoose(emissiveTriangles[slot], slot, uRemapped)];
        vec3 bary = sampleTriangleBarycentrics(vec2(nextRandom(rng), nextRandom(rng)));
        SurfacePoint light = surfaceAt(entry.triangle, bary.yz);
        toLight = light.position - p.position;
        lightDistance = length(toLight);
        toLight /= lightDistance;
        float cosLight = dot(light.geometricNormal, -toLight);
        if (cosLight <= 0.0 || dot(toLight, side) <= 0.0) return vec3(0.0);
        float area = triangleArea(entry.triangle);
        float pdfLight = areaLightShare() * areaToSolidAnglePdf(entry.pdf / area, lightDistance, cosLight);
        float pdfLobe = diffuseLobePdf(m, n, toViewer, toLight, wavelengths.lambda_nm.x);
        float misWeight = pdfLight / (pdfLight + pdfLobe);
        value = emittedRadiance(pltMaterial(light), light, -toLight, wavelengths.lambda_nm) * (misWeight / pdfLight);
        coherence = coherenceFromAreaSource(area);
    } else {
        GpuPunctualLight l = punctualLights[choice - (tile.emissiveCount > 0u ? 1u : 0u)];
        float intensity = 1.0;  // geometric factor: spot cone and 1/d²
        if (l.type == 2u) {  // directional: irradiance, from infinitely far
            toLight = -normalize(l.direction);
            lightDistance = 1e30;
            coherence = coherenceFromDistantSource(6.8e-5);  // the sun's solid angle
        } else {
            toLight = l.position - p.position;
            lightDistance = length(toLight);
            toLight /= lightDistance;
            float spot = 1.0;
            if (l.type == 1u) {
                float cosAngle = dot(normalize(l.direction), -toLight);
                spot = clamp((cosAngle - l.cosOuter) / max(l.cosInner - l.cosOuter, 1e-4), 0.0, 1.0);
                spot *= spot;
            }
            intensity = spot / (lightDistance * lightDistance);
            coherence = coherenceFromPointSource();
        }
        if (dot(toLight, side) <= 0.0 || intensity <= 0.0 || l.spectrumScale <= 0.0) return vec3(0.0);
        float share = 1.0 / float(choices);
        value = emissionSpectrum4(vec4(l.spectrum, l.spectrumScale), wavelengths.lambda_nm) * (intensity / share);
    }
    if (all(equal(value, vec4(0.0)))) return vec3(0.0);
    // Aim the shadow ray from the lifted origin at the light point itself: aiming it
    // along toLight would reach the light's own plane early by offset / cos θ_light.
    Ray shadow;
    shadow.origin = offsetRayOrigin(p.position, side);
    float shadowLength = 1.0 / 0.0;
    shadow.direction = toLight;
    if (lightDistance < 1e29) {
        vec3 segment = p.position + toLight * lightDistance - shadow.origin;
        shadowLength = length(segment);
        shadow.direction = segment / shadowLength;
        shadowLength *= 1.0 - 1e-4;
    }
    bool truncated;
    bool blocked = traceAny(shadow, shadowLength, truncated);
    if (truncated) atomicAdd(stats.truncatedRays, 1u);
    if (blocked) return vec3(0.0);
    Beam beam = sourceBeam(value, -toLight, coherence);
    beamPropagate(beam, lightDistance < 1e29 ? lightDistance : 0.0);
    applyDiffuse(beam, m, n, toViewer, wavelengths.lambda_nm, 1.0);
    return carryToCamera(beam, i, false);
}

// The emitter that vertex i's sampled ray hit (vertex i + 1), MIS-weighted against NEE
// from vertex i, scattered at i with its recorded lobe and carried to the camera.
vec3 emitterHit(uint i) {
    SurfacePoint light = path[i + 1u].surface;
    vec3 toLight = light.position - path[i].position;
    float lightDistance = length(toLight);
    toLight /= lightDistance;
    PltMaterial emitter = path[i + 1u].material;
    float misWeight = 1.0;
    if ((path[i].lobe & kVertexDelta) == 0u) {
        // The triangle's slot in the alias table is in its flags (gpu_scene.cpp).
        uint emissiveSlot = light.flags >> kTriangleEmissiveSlotShift;
        float pdfSelect = (light.flags & kTriangleEmissive) != 0u ? emissiveTriangles[emissiveSlot].pdf : 0.0;
        float pdfLight = areaLightShare() * areaToSolidAnglePdf(pdfSelect / triangleArea(light.triangle), lightDistance,
                                                                 dot(light.geometricNormal, -toLight));
        float pdfLobe = vertices[slotBase + i].pdf;  // without the survival probability
        misWeight = pdfLobe / (pdfLobe + pdfLight);
    }
    vec4 value = emittedRadiance(emitter, light, -toLight, wavelengths.lambda_nm) * misWeight;
    if (all(equal(value, vec4(0.0)))) return vec3(0.0);
    Beam beam = sourceBeam(value, -toLight, coherenceFromAreaSource(triangleArea(light.triangle)));
    beamPropagate(beam, lightDistance);
    scatterRecorded(beam, i);
    return carryToCamera(beam, i, dispersive(i));
}

void main() {
    uvec2 pixel;
    uint slot;
    if (!tilePixel(tile, pixel, slot)) return;
    uint pixelIndex = pixel.y * frame.dispatch.imageSize.x + pixel.x;
    uint count = min(vertexCounts[slot], kPathSlots);
    if (count == 0u) {
        radiance[pixelIndex] = vec4(0.0);
        return;
    }
    slotBase = slot * kPathSlots;
    loadPath(count);
    RandomStream pathRng = pathStream(pixel, tile.sampleIndex, frame.seed);
    wavelengths = sampleWavelengths(nextRandom(pathRng));
    RandomStream rng = lightStream(pixel, tile.sampleIndex, frame.seed);

    // Emission of x1 itself, seen directly.
    SurfacePoint x1 = path[0].surface;
    vec3 toCamera = path[0].toViewer;
    vec4 emitted = emittedRadiance(path[0].material, x1, toCamera, wavelengths.lambda_nm);
    vec3 rgb = vec3(0.0);
    if (any(greaterThan(emitted, vec4(0.0)))) {
        Beam beam = sourceBeam(emitted, toCamera, coherenceFromAreaSource(triangleArea(x1.triangle)));
        beamPropagate(beam, distance(x1.position, cameraPosition()));
        rgb += measure(beam, false);
    }
    for (uint i = 0u; i < count; ++i) {
        rgb += nextEvent(i, rng);
        if ((path[i].lobe & kVertexNextIsEmitter) != 0u && i + 1u < count) rgb += emitterHit(i);
    }
    radiance[pixelIndex] = vec4(rgb, 1.0);
}
