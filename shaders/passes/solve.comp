#version 460
// PLT solve pass (forward): for each path recorded by the sample pass, beams are sourced
// at the lights — next-event estimation at every vertex and the emitters the path hit,
// with MIS between the two — and carried vertex by vertex to the detector with the
// materials' Mueller operators. At the detector a path's beams are summed in the camera's
// frame and measured once: S0 per wavelength → spectral MIS → linear Rec.709
// (lib/detector.glsl).
// With tile.resample the carry stops before the non-delta scatter at the visible point x1:
// the beams arriving there become this frame's reservoir candidates (docs/resampling.md),
// and only what goes through x1's delta lobes is measured here — or, where x1 is a
// mirror receiver's mirror, the carry stops before the scatter at the point the mirror
// sees, and what x1's other lobes bring is measured here.
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_scalar_block_layout : require
#extension GL_EXT_shader_explicit_arithmetic_types_int64 : require
#extension GL_EXT_control_flow_attributes : require

#define SCENE_BINDING kSolveSceneBinding
#include "shared/frame_layout.h"
#include "shared/plt_layout.h"
#include "lib/camera.glsl"
#include "lib/detector.glsl"
#include "lib/grating_connection.glsl"
#include "lib/plt_path.glsl"
#include "lib/punctual_lights.glsl"
#include "lib/mirror_receiver.glsl"
#include "lib/reservoir.glsl"
#include "lib/materials/volume.glsl"

layout(local_size_x = kTileSize, local_size_y = kTileSize) in;

layout(set = 0, binding = kSolveFrameBinding, scalar) readonly buffer FrameBuffer { FrameConstants frame; };
layout(set = 0, binding = kSolveGBufferBinding, scalar) readonly buffer GBuffer { GBufferTexel gbuffer[]; };
layout(set = 0, binding = kSolveVerticesBinding, scalar) readonly buffer VertexBuffer { PathVertex vertices[]; };
layout(set = 0, binding = kSolveCountsBinding, scalar) readonly buffer CountBuffer { uint vertexCounts[]; };
layout(set = 0, binding = kSolveStatsBinding, scalar) buffer StatsBuffer { FrameStats stats; };
layout(set = 0, binding = kSolveRadianceBinding, scalar) buffer RadianceBuffer { vec4 radiance[]; };
layout(set = 0, binding = kSolveResampleBinding, scalar) readonly buffer ResampleBuffer { ResampleConstants resampling; };
layout(push_constant, scalar) uniform Push { TilePush tile; };
#include "lib/vertex_light.glsl"
// 0: the plt-only pipeline. lavapipe executes both sides of every branch under a mask, so
// code that a pipeline never needs costs time unless a constant removes it.
layout(constant_id = kSolveResamplingConstantId) const uint kResamplingPipeline = 1u;
// plt's x1 direct light (its emission and NEE) is the sample pass's, which the driver
// translates beside this one at start-up (docs/performance.md "Start-up"); the
// resampling solve draws x1's light sample as the direct candidate itself.
const bool kSolvesAtX1 = kResamplingPipeline != 0u;

uint slotBase;
SpectralResponse response;  // the wavelengths' measurement, for every beam of the path

VertexData path[kPathSlots];

// path[i] by selects, for i not a constant: read or written at a loop index, the array
// would live in lavapipe's scratch memory (docs/performance.md "Constant tables on
// lavapipe"), and the carry reads it at every step.
VertexData pathVertex(uint i) {
    VertexData d = path[0];
    [[unroll]] for (uint j = 1u; j < kPathSlots; ++j)
        if (j == i) d = path[j];
    return d;
}
void setPathVertex(uint i, VertexData d) {
    [[unroll]] for (uint j = 0u; j < kPathSlots; ++j)
        if (j == i) path[j] = d;
}

// Where x1's light is measured (lib/camera.glsl cameraEye); loadPath sets path[0].
vec3 cameraPosition() { return cameraEye(frame, path[0].position); }

void loadPath(uint count) {
    vec3 previous = vec3(0.0);
    for (uint i = 0u; i < count; ++i) {
        PathVertex v = vertices[slotBase + i];
        SurfacePoint p = surfaceAt(v.triangle, unpackUnorm2x16(v.barycentrics));
        vec3 viewer = i == 0u ? cameraEye(frame, p.position) : previous;
        previous = p.position;
        setPathVertex(i, vertexData(p, normalize(viewer - p.position), pltMaterial(p),
                                    lobeChoiceFromRecord(v.lobeShares), v.lobe, v.pdf * v.survival));
    }
}

// The glass whose inside the segment between vertex `near` and the next one, `far`, runs
// through, or kInvalidIndex: near sent it into its glass (refracted in from the front, or
// reflected inside), or it reaches far's glass from behind the front.
uint segmentMedium(VertexData near, VertexData far) {
    if (isGlass(near.material) && lobeTransmits(near.lobe) == near.viewerInFront) return near.surface.material;
    if (isGlass(far.material) && !far.viewerInFront) return far.surface.material;
    return kInvalidIndex;
}

// Propagation from vertex `far` to `near`, with the volume's absorption on the way.
void propagateSegment(inout Beam beam, VertexData near, VertexData far) {
    float length_m = distance(far.position, near.position);
    beamPropagate(beam, length_m);
    if (sceneHas(kSceneFeatureVolume)) {
        uint medium = segmentMedium(near, far);
        if (medium != kInvalidIndex) beamScale(beam, volumeTransmittance(medium, length_m, wavelengths.lambda_nm));
    }
}

// Carries a beam arriving at vertex `from` (unscattered) down the path: it scatters at
// every vertex from `from` down to `lastScatter` — at `from` through the non-delta lobes
// with pdf 1 for NEE (the light sample's pdf is in its weight), else with the lobe each
// vertex recorded — and propagates to the receiver: the camera for lastScatter = 0, the
// vertex lastScatter − 1 (unscattered) otherwise. A grating connection's beam arrives at
// the grating point `gratingPoint` instead, which scatters it first by its order and sends
// it straight to `from`. With `split` the result at the receiver is the interface part
// of vertex lastScatter and `basePart` its base part (docs/resampling.md "Glossy x2").
// This is the pass's only scatter site: each inlined copy of the material operators
// costs lavapipe translation time at every start (docs/performance.md "Start-up").
void carry(inout Beam beam, uint from, uint lastScatter, bool nee, bool connection, VertexData gratingPoint,
           inout bool heroOnly, bool split, out Beam basePart) {
    basePart = sourceBeam(vec4(0.0), beam.frame.direction, beam.coherence);
    VertexData later = path[0];  // the vertex the beam comes from (set before it is read)
    connection = sceneHas(kSceneFeatureGrating) && connection;
    for (int v = int(from) + (connection ? 1 : 0); v >= int(lastScatter); --v) {
        bool atGrating = connection && v > int(from);
        VertexData d = atGrating ? gratingPoint : pathVertex(v);
        if (v < int(from)) propagateSegment(beam, d, later);
        else if (connection && v == int(from)) beamPropagate(beam, distance(later.position, d.position));
        later = d;
        bool neeScatter = nee && v == int(from);
        if (sceneHasDeltaLobes() && !neeScatter && (d.lobe & kVertexDelta) != 0u) {
            materialApplyDelta(beam, d.material, d.normal, d.toViewer, d.lobe, d.viewerInFront, wavelengths.lambda_nm,
                          d.pdf);
            heroOnly = heroOnly || (d.lobe & kVertexDispersive) != 0u;
        } else {
            vec4 base;
            materialApplyScatter(beam, d.material, d.normal, d.toViewer, wavelengths.lambda_nm, neeScatter ? 1.0 : d.pdf,
                                 base);
            if (kResamplingPipeline != 0u && split && v == int(lastScatter))
                basePart = materialBasePart(beam, d.normal, d.toViewer, base);
        }
    }
    VertexData receiver = pathVertex(lastScatter - 1u);
    if (kResamplingPipeline != 0u && split) propagateSegment(basePart, receiver, later);
    if (lastScatter > 0u) propagateSegment(beam, receiver, later);
    else beamPropagate(beam, distance(path[0].position, cameraPosition()));
}

// sampleAreaLightPoint's pdf per unit area of a point on this emitter.
float areaLightPointPdf(SurfacePoint light) {
    uint emissiveSlot = light.flags >> kTriangleEmissiveSlotShift;
    float pdfSelect = (light.flags & kTriangleEmissive) != 0u ? emissiveTriangles[emissiveSlot].pdf : 0.0;
    return pdfSelect / triangleArea(light.triangle);
}

// NEE's solid-angle pdf from vertex x of reaching the emitter its sampled ray hit.
float emitterLightPdf(VertexData x, VertexData emitter) {
    SurfacePoint light = emitter.surface;
    vec3 toLight = light.position - x.position;
    float lightDistance = length(toLight);
    return areaLightShare() * areaToSolidAnglePdf(areaLightPointPdf(light), lightDistance,
                                                  dot(light.geometricNormal, -toLight / lightDistance));
}

// ---- grating connections (lib/grating_connection.glsl) -----------------------------------

// Whether the solve pass connects from vertex i through the grating planes: at x1 and x2,
// where i has non-delta lobes. The host gives no planes to resampling frames (plt only:
// docs/resampling.md "Grating connections").
bool gratingConnectionFrom(uint i, VertexData x) {
    if (tile.gratingPlanes == 0u || !hasAreaLights() || i >= kGratingConnectionVertices) return false;
    PltMaterial m = x.material;  // once: the predicate is a macro
    return hasNonDeltaLobe(m);
}
#define connectsAt(i, x) (sceneHas(kSceneFeatureGrating) && gratingConnectionFrom(i, x))

// The connection's pdf of the path vertex x (i) → g (i + 1, a grating) → emitter (i + 2,
// the emitter it hit), which x's lobe and g's order sampled; 0 where no connection could
// have made it.
float connectionPdfOfPath(uint i, VertexData x, VertexData g, VertexData emitter) {
    if (!connectsAt(i, x) || (x.lobe & kVertexDelta) != 0u || lobeKind(g.lobe) != kLobeGratingOrder ||
        g.material.gratingTransmits)
        return 0.0;
    uint plane = gratingPlaneOf(g.surface, tile.gratingPlanes);
    if (plane == kInvalidIndex) return 0.0;
    SurfacePoint light = emitter.surface;
    return connectionPdf(x.position, g.position, light, areaLightPointPdf(light), plane, tile.gratingPlanes,
                         lobeOrder(g.lobe));
}

// A grating connection from vertex i: a plane, an order and a light point; the point g on
// the plane where that order joins them; x to g traced, g to the light left in `shadow`.
// The beam arrives at g (unscattered); `gratingPoint` is g as a path vertex that sampled the order with the
// probability pdf_connection + pdf_path, so that the carry's scatter there weighs the
// connection by the balance heuristic against i's lobes having sampled the direction to
// g and g's lobe the order.
bool gratingConnectionBeam(VertexData vertex, inout RandomStream rng, out Beam beam, out VertexData gratingPoint,
                           out ShadowRay shadow) {
    uint plane = min(uint(nextRandom(rng) * float(tile.gratingPlanes)), tile.gratingPlanes - 1u);
    GpuGratingPlane surface = gratingPlanes[plane];
    GpuGrating grating = materialGratings[surface.material];
    float orders[kGratingSlots];
    connectionOrderProbabilities(grating, orders);
    float orderPmf;
    int order = sampleGratingOrder(orders, nextRandom(rng), orderPmf);
    float lightPdfArea;
    SurfacePoint light = sampleAreaLightPoint(areaLightDraws(rng), lightPdfArea);
    vec3 x = vertex.position;
    float c = float(order) * wavelengths.lambda_nm.x * 1e-3 / grating.pitch_um;
    vec3 g;
    if (!solveGratingPoint(x, light.position, surface.point, surface.normal,
                           surfaceGratingVector(surface.normal, grating.orientation_rad), c, g))
        return false;
    vec3 toGrating = g - x, toLight = light.position - g;
    float gratingDistance = length(toGrating), lightDistance = length(toLight);
    toGrating /= gratingDistance;
    toLight /= lightDistance;
    if (dot(light.geometricNormal, -toLight) <= 0.0 || !lightSideReachable(vertex, toGrating)) return false;
    // x must see g itself on one of the plane's triangles, and g the light.
    Ray ray;
    ray.origin = offsetRayOrigin(x, dot(toGrating, vertex.side) > 0.0 ? vertex.side : -vertex.side);
    ray.direction = toGrating;
    Hit hit = traceClosest(ray, gratingDistance * 1.01 + 1e-3);
    if (hit.truncated) atomicAdd(stats.truncatedRays, 1u);
    if (hit.triangle == kInvalidIndex) return false;
    SurfacePoint at = surfaceAt(hit.triangle, vec2(hit.u, hit.v));
    if (gratingPlaneOf(at, tile.gratingPlanes) != plane || distance(at.position, g) > 1e-3 * (1.0 + gratingDistance))
        return false;
    PltMaterial m = pltMaterial(at);
    if (!isGrating(m) || m.gratingTransmits) return false;
    m.viewerInFront = dot(at.geometricNormal, toGrating) < 0.0;
    vec3 n = m.viewerInFront ? at.shadingNormal : -at.shadingNormal;  // x's side
    shadow.ray.origin = offsetRayOrigin(g, m.viewerInFront ? at.geometricNormal : -at.geometricNormal);
    vec3 segment = light.position - shadow.ray.origin;
    shadow.ray.direction = normalize(segment);
    shadow.length_m = length(segment) * (1.0 - 1e-4);

    float pdfConnection = connectionPdf(x, g, light, lightPdfArea, plane, tile.gratingPlanes, order);
    float pdfPath = materialPdf(vertex.material, vertex.lobes, vertex.normal, vertex.toViewer, toGrating,
                                wavelengths.lambda_nm.x) *
                    gratingOrderSamplePmf(m, n, toGrating, order, wavelengths.lambda_nm.x);
    vec4 value = emissionSpectrum4(surfaceEmission(light.material, light.texCoords), wavelengths.lambda_nm);
    if (!(pdfConnection > 0.0) || all(equal(value, vec4(0.0)))) return false;
    beam = sourceBeam(value, -toLight, coherenceFromAreaSource(triangleArea(light.triangle)));
    beamPropagate(beam, lightDistance);
    gratingPoint = vertex;
    gratingPoint.position = g;
    gratingPoint.normal = n;
    gratingPoint.toViewer = -toGrating;
    gratingPoint.viewerInFront = m.viewerInFront;
    gratingPoint.triangle = hit.triangle;
    // Dispersive: the point is the hero's, other wavelengths leave elsewhere (hero only).
    gratingPoint.lobe = packLobe(kLobeGratingOrder, order, kVertexDelta | (order != 0 ? kVertexDispersive : 0u));
    gratingPoint.pdf = pdfConnection + pdfPath;
    gratingPoint.material = m;
    gratingPoint.surface = at;
    return true;
}

// The emission of vertex i + 1 (`emitter`) arriving at vertex i (x) along the path
// (unscattered), MIS-weighted against NEE from x where NEE could have sampled it;
// `before`: vertex i − 1.
bool emitterBeam(uint i, VertexData before, VertexData x, VertexData emitter, out Beam beam) {
    SurfacePoint light = emitter.surface;
    vec3 toLight = normalize(light.position - x.position);
    float misWeight = 1.0;
    if ((x.lobe & kVertexDelta) == 0u && hasNonDeltaLobe(x.material)) {
        float pdfLobe = vertices[slotBase + i].pdf;  // without the survival probability
        misWeight = pdfLobe / (pdfLobe + emitterLightPdf(x, emitter));
    } else if (sceneHas(kSceneFeatureGrating) && i > 0u) {
        // Through a grating order from vertex i − 1, which a connection could have made.
        float pdfConnection = connectionPdfOfPath(i - 1u, before, x, emitter);
        float pdfPath = vertices[slotBase + i - 1u].pdf * vertices[slotBase + i].pdf;
        if (pdfConnection > 0.0) misWeight = pdfPath / (pdfPath + pdfConnection);
    }
    vec4 value = emittedRadiance(emitter.material, light, -toLight, wavelengths.lambda_nm) * misWeight;
    if (all(equal(value, vec4(0.0)))) return false;
    beam = sourceBeam(value, -toLight, coherenceFromAreaSource(triangleArea(light.triangle)));
    propagateSegment(beam, x, emitter);  // an emitter inside glass is seen through its volume
    return true;
}

bool emitterHitAt(VertexData x, uint i, uint count) { return (x.lobe & kVertexNextIsEmitter) != 0u && i + 1u < count; }
#define environmentHitAt(x) (hasEnvironment() && ((x).lobe & kVertexNextIsEnvironment) != 0u)

// The environment's light arriving at vertex i along its sampled ray, which left the
// scene: MIS-weighted against NEE from i where NEE could have sampled the direction.
bool environmentBeam(uint i, VertexData x, out Beam beam) {
    vec3 toLight = unpackDirection(vertices[slotBase + i].direction);
    float pdfDirection = environmentPdf(toLight);
    float misWeight = 1.0;
    if ((x.lobe & kVertexDelta) == 0u && hasNonDeltaLobe(x.material)) {
        float pdfLobe = vertices[slotBase + i].pdf;  // without the survival probability
        misWeight = pdfLobe / (pdfLobe + environmentShare() * pdfDirection);
    }
    vec4 value = emissionSpectrum4(environmentEmission(toLight), wavelengths.lambda_nm) * misWeight;
    if (all(equal(value, vec4(0.0)))) return false;
    beam = sourceBeam(value, -toLight, environmentCoherence(pdfDirection));  // from infinitely far
    return true;
}

// The beam of one light event at vertex i (x), arriving at x (unscattered) and weighted:
// NEE from x (MIS-weighted, divided by the light's pdf; found once `shadow` is clear),
// or the emitter that x's sampled ray hit, `next` (MIS-weighted; the lobe's pdf is
// applied by the scatter at x). `before`: vertex i − 1.
bool eventBeam(uint i, VertexData before, VertexData x, VertexData next, bool nee, uint count,
               inout RandomStream rng, out Beam beam, out ShadowRay shadow) {
    if (nee) {
        LightSample ls;
        if (!sampleLightBeforeShadow(x, rng, ls, shadow)) return false;
        beam = ls.beam;
        beamScale(beam, vec4(nextEventWeight(x, ls, i >= tile.maxDepth)));
        return true;
    }
    if (environmentHitAt(x)) return environmentBeam(i, x, beam);
    return emitterHitAt(x, i, count) && emitterBeam(i, before, x, next, beam);
}

// Whether the path sample is split at its x2, vertex i (docs/resampling.md "Glossy x2";
// spatiotemporal frames): x2 has a diffuse base under a glossy or mirror interface. The
// base's beams leave x2 the same way toward every receiver (up to the interface's
// transmittance toward it), so a sample of them may move; the interface's may not.
bool splitsAt(uint i, uint count) {
    if (resampling.splitGlossyX2 == 0u || count <= i) return false;
    PltMaterial m = pathVertex(i).material;
    return m.kind != kMaterialDiffuse && hasDiffuseBase(m) && !isGlass(m) && !isGrating(m);
}

// Every light path through vertices first.. of the pixel, per vertex NEE, the emitter hit
// and the grating connection, in path order (the order the light stream is drawn in),
// except NEE at the vertices up to the receiver (x1, or a mirror receiver: measured by
// directLightAtX1 in plt, the direct candidate when resampling) and the emitters seen
// through a mirror receiver's mirror (the final pass measures those). lastScatter = 0:
// carried to the camera and measured; receiver + 1: stopped before the receiver's
// scatter and added to `r` — all of it, or with `split` x2's base part to `r` and its
// interface part to `interfacePart`.
vec3 solvePaths(uint first, uint lastScatter, uint receiver, uint count, bool split, inout RandomStream rng,
                inout Reservoir r, inout Reservoir interfacePart) {
    DetectorSum detector = emptyDetectorSum();
    uint invalid = 0u;
    // Without gratings no trip is a grating connection's: every trip runs the code of every
    // kind, masked (docs/performance.md "Branches on lavapipe"), so such trips only cost.
    // plt starts at x1, whose NEE the sample pass measured: at its emitter hit. Resampling
    // frames start at the receiver or at the vertex after it, lane by lane: a multiple of
    // `kinds` apart, which keeps each trip's kind the same for all lanes (skipping at some
    // lanes only would mix the kinds in every trip).
    const uint kinds = sceneHas(kSceneFeatureGrating) ? 3u : 2u;
    for (uint event = kinds * first + (kResamplingPipeline == 0u ? 1u : 0u); event < kinds * count; ++event) {
        uint i = event / kinds;
        uint kind = event % kinds;  // 0: NEE, 1: emitter hit, 2: grating connection
        Beam beam;
        VertexData gratingPoint = path[0];  // a connection's
        bool heroOnly = false;
        bool solvedElsewhere = (kind == 0u && i <= receiver) || (kind == 1u && i < receiver);
        // The trip's vertices, each read once (pathVertex selects over every slot).
        VertexData x = pathVertex(i), next = pathVertex(i + 1u);
        VertexData before = sceneHas(kSceneFeatureGrating) ? pathVertex(i - 1u) : x;
        // NEE and the connection leave their shadow ray to one traversal here.
        ShadowRay shadow;
        bool found = kind == 2u ? connectsAt(i, x) && gratingConnectionBeam(x, rng, beam, gratingPoint, shadow)
                                : !solvedElsewhere && eventBeam(i, before, x, next, kind == 0u, count, rng, beam, shadow);
        if (!found || (kind != 1u && !shadowRayClear(shadow))) continue;
        Beam basePart;
        carry(beam, i, lastScatter, kind != 1u, kind == 2u, gratingPoint, heroOnly, split, basePart);
        // The plt pipeline measures every path: its module keeps no reservoir code.
        if (kResamplingPipeline == 0u || lastScatter == 0u) {
            if (!addToDetector(detector, beam, heroOnly, frame.worldFromCamera[0].xyz)) ++invalid;
        } else if (split) {
            // A part that is dark (a delta lobe at x2 has no base) takes no beam slot.
            if (any(greaterThan(beamIntensity(basePart), vec4(0.0))))
                addStoredBeam(r, basePart, heroOnly, resampling.beamsPerPixel);
            if (any(greaterThan(beamIntensity(beam), vec4(0.0))))
                addStoredBeam(interfacePart, beam, heroOnly, resampling.beamsPerPixel);
        } else {
            addStoredBeam(r, beam, heroOnly, resampling.beamsPerPixel);
        }
    }
    if (invalid > 0u) atomicAdd(stats.invalidBeams, invalid);
    return detectorRgb(detector, response, tile);
}

// ---- resampling: the candidate reservoirs of x1 ------------------------------------------

// The direct layer's candidate: NEE at x1 (light sampling alone covers every emitter, so
// the BSDF's own hits of x2's emission need no MIS: they are left out of the indirect layer).
Reservoir candidateFromLight(LightSample ls, vec3 x1) {
    Reservoir r = emptyReservoir();
    r.h.x1 = x1;
    r.h.x2 = ls.point;
    r.h.n2 = ls.kind == kSampleSurface ? packDirection(ls.normal) : ls.light;
    r.h.info = sampleInfo(ls.kind, true, 0u, 0u) | kSampleLight;
    r.h.x2Triangle = ls.kind == kSampleSurface ? ls.emitter : kInvalidIndex;
    addStoredBeam(r, ls.beam, false, 1u);
    return r;
}

// The light that the receiver's sampled ray reached — an emitter's front, or the
// environment where the path left the scene — as a light sample (`receiver`: its vertex;
// its pdf is NEE's density of that point): the direct layer's second candidate. The
// path's ray found it, so it needs no shadow ray. False where the ray reached no light
// or the receiver took a delta lobe (its light is solved per pixel).
bool lightSampleOfPath(uint receiver, uint count, out LightSample ls) {
    VertexData x = pathVertex(receiver);
    if ((x.lobe & kVertexDelta) != 0u) return false;
    ls.normal = vec3(0.0);
    ls.emitter = kInvalidIndex;
    float lightDistance = 0.0;
    Coherence coherence;
    if (environmentHitAt(x)) {
        ls.toLight = unpackDirection(vertices[slotBase + receiver].direction);
        float pdfDirection = environmentPdf(ls.toLight);
        ls.pdf = environmentShare() * pdfDirection;
        ls.emission = environmentEmission(ls.toLight);
        ls.point = ls.toLight;
        ls.kind = kSampleDirectional;
        ls.light = kEnvironmentLight;
        coherence = environmentCoherence(pdfDirection);
    } else if (emitterHitAt(x, receiver, count)) {
        VertexData emitter = pathVertex(receiver + 1u);
        SurfacePoint light = emitter.surface;
        lightDistance = distance(light.position, x.position);
        ls.toLight = (light.position - x.position) / lightDistance;
        ls.pdf = emitterLightPdf(x, emitter);
        ls.emission = surfaceEmission(light.material, light.texCoords);
        ls.point = light.position;
        ls.normal = light.geometricNormal;
        ls.emitter = light.triangle;
        ls.kind = kSampleSurface;
        coherence = coherenceFromAreaSource(triangleArea(light.triangle));
    } else {
        return false;
    }
    ls.beam = sourceBeam(emissionSpectrum4(ls.emission, wavelengths.lambda_nm), -ls.toLight, coherence);
    beamPropagate(ls.beam, lightDistance);
    return true;
}

// The indirect layer's candidate before its beams: x2 = the vertex after the receiver
// (vertex `receiver`). solvePaths adds the beams that arrive at the receiver through x2 —
// NEE at x2 and beyond, emitter hits beyond (not x2's own emission: the direct layer has
// it) — stopped before the receiver's scatter; with `split`, only what x2's diffuse base
// sends, so that the sample is rough.
Reservoir indirectCandidate(uint receiver, bool split) {
    VertexData x2 = pathVertex(receiver + 1u);
    Reservoir r = emptyReservoir();
    r.h.x1 = pathVertex(receiver).position;
    r.h.x2 = x2.position;
    r.h.n2 = packDirection(x2.surface.geometricNormal);
    r.h.x2Triangle = x2.surface.triangle;
    bool rough = x2.material.kind == kMaterialDiffuse || split;
    r.h.info = sampleInfo(kSampleSurface, rough, 0u, 0u);
    return r;
}

// A one-candidate reservoir (RIS with M = 1): W = (p̂/pdf) / p̂ = 1/pdf where p̂ > 0.
// light: a light sample (the direct layer's).
void finishCandidate(inout Reservoir r, float pdf, Receiver rc, bool light) {
    r.h.heroU = sampleWavelengthsU;
    float target = targetOf(r, rc, resampling.target, light);
    bool kept = sampleKind(r.h) != kSampleNone && target > 0.0 && pdf > 0.0 && !isinf(1.0 / pdf);
    r.h.W = kept ? 1.0 / pdf : 0.0;
    r.h.targetValue = kept ? target : 0.0;
    r.h.x1 = rc.position;
    r.h.n1 = packDirection(rc.normal);
    r.h.material = rc.material;
    r.h.M = 1.0;
    if (!kept) r.h.info = kSampleNone;
}

// One candidate of two one-sample reservoirs, by RIS between them: M = 1,
// W = (w_a + w_b) / p̂(chosen), w = p̂ · W. A split path's base and interface parts
// (docs/resampling.md "Glossy x2": disjoint parts of the integrand, x2's two lobes, drawn
// with the same pdf, each its own technique) and the direct layer's two light samples
// (each W already 1 / (p_NEE + p_lobe): multiple importance RIS, "Direct candidates").
Reservoir pickOneOfTwo(Reservoir a, Reservoir b, inout RandomStream rng) {
    Merge merge = beginMerge();
    streamSource(merge, 0, a.h.targetValue * a.h.W, 0.0);
    streamSource(merge, 1, b.h.targetValue * b.h.W, nextRandom(rng));
    Reservoir chosen = merge.chosen == 1 ? b : a;
    chosen.h.W = contributionWeight(merge, 1.0, chosen.h.targetValue);
    if (merge.chosen < 0) chosen.h.info = kSampleNone;
    return chosen;
}

// Where x1's mirror looks, traced as the sample pass traces the mirror lobe, so that a
// path that took the mirror reached the same point, bit for bit: the pixel's mirror
// receiver where mirrorReceiverMaterial accepts that point (docs/resampling.md "Mirror
// receivers"), and the point as every later pass rebuilds it from the texel.
MirrorTexel traceMirror(GBufferTexel g, out SurfacePoint seen) {
    MirrorTexel none = MirrorTexel(kInvalidIndex, 0u);
    SurfacePoint p = surfaceAt(g.triangle, g.barycentrics);
    vec3 toViewer = normalize(cameraEye(frame, p.position) - p.position);
    bool viewerInFront = dot(p.geometricNormal, toViewer) > 0.0;
    vec3 side = leavingSide(p, viewerInFront, false);
    vec3 direction = reflect(-toViewer, viewerInFront ? p.shadingNormal : -p.shadingNormal);
    if (dot(direction, side) <= 0.0) return none;
    Hit hit = traceNext(p.position, side, direction);
    if (hit.truncated) atomicAdd(stats.truncatedRays, 1u);
    if (hit.triangle == kInvalidIndex) return none;
    MirrorTexel texel = MirrorTexel(hit.triangle, packedBarycentrics(surfaceAt(hit.triangle, vec2(hit.u, hit.v))));
    seen = surfaceAt(texel.triangle, unpackUnorm2x16(texel.barycentrics));
    return mirrorReceiverMaterial(seen.material) ? texel : none;
}

void storeEmpty(uint pixelIndex) {
    for (uint layer = 0u; layer < kReservoirLayers; ++layer) storeTo(currentStore(resampling, layer), pixelIndex, emptyReservoir());
}

void main() {
    uvec2 pixel;
    uint slot;
    if (!tilePixel(tile, pixel, slot)) return;
    uint pixelIndex = pixel.y * frame.dispatch.imageSize.x + pixel.x;
    uint count = min(vertexCounts[slot], kPathSlots);
    bool resample = kResamplingPipeline != 0u && tile.resample != 0u;
    if (count == 0u) {
        if (kSolvesAtX1) radiance[pixelIndex] = vec4(hasEnvironment() ? environmentSeen(pixelIndex) : vec3(0.0), 0.0);
        // (plt: the sample pass wrote the environment seen)
        if (resample) {
            storeEmpty(pixelIndex);
            storeMirrorTexel(resampling, pixelIndex, MirrorTexel(kInvalidIndex, 0u));
        }
        return;
    }
    slotBase = slot * kPathSlots;
    RandomStream pathRng = pathStream(pixel, tile.sampleIndex, frame.seed);
    sampleWavelengthsU = nextRandom(pathRng);
    wavelengths = sampleWavelengths(sampleWavelengthsU);
    response = spectralResponse(wavelengths);
    loadPath(count);
    RandomStream rng = lightStream(pixel, tile.sampleIndex, frame.seed);

    Receiver rc = vertexReceiver(path[0]);
    // plt adds to x1's direct light, which the sample pass wrote.
    vec3 rgb = kSolvesAtX1 ? emissionAtX1(path[0]) : radiance[pixelIndex].rgb;
    // plt: every path after x1 is measured here (x1's direct light is the sample pass's,
    // lib/vertex_light.glsl x1DirectLight). Resampling, where
    // x1 has non-delta lobes: NEE at x1 is the direct candidate; the BSDF path is the
    // indirect candidate when x1 sampled a non-delta lobe, and is measured here through
    // x1's delta lobe otherwise (no other receiver can reach the same x2). Where x1 is a
    // mirror receiver's mirror, the receiver is vertex 1 when the path took the mirror —
    // the candidates are drawn there, with the mirror's selection probability in their
    // pdf — and x1's other lobes are measured here; a path that took another lobe leaves
    // empty candidates (docs/resampling.md "Mirror receivers").
    MirrorTexel mirror = MirrorTexel(kInvalidIndex, 0u);
    SurfacePoint seen;
    GBufferTexel g = gbuffer[pixelIndex];
    if (mirrorReceiversOn(resampling) && resample && mirrorReceives(path[0].material, path[0].normal, path[0].toViewer))
        mirror = traceMirror(g, seen);
    bool mirrored = mirror.triangle != kInvalidIndex;
    bool candidates = resample && (mirrored || resamplesAt(rc.bsdf));
    bool reached = !mirrored || (count > 1u && lobeKind(path[0].lobe) == kLobeSpecularReflection &&
                                 path[1].surface.triangle == mirror.triangle);
    uint r = mirrored && reached ? 1u : 0u;  // the receiver's vertex
    float reachPdf = r == 1u ? vertices[slotBase].pdf : 1.0;
    // A mirror receiver's material is vertex 1's where the path reached it (a path that
    // did not leaves empty candidates, whose target is never evaluated).
    Receiver receiver = rc;
    if (mirrored) {
        receiver = receiverFrom(seen, path[1].material, g.position);
        receiver.material |= kMirrorReceiverFlag;
    }
    // The direct layer's candidates, by multiple importance RIS (balance heuristic): NEE's
    // light sample and the light the receiver's own sampled ray reached, each weighed
    // p̂ / (p_NEE + p_lobe) at its direction (docs/resampling.md "Direct candidates").
    Reservoir direct = emptyReservoir();
    Reservoir directOfPath = emptyReservoir();
    Reservoir indirect = emptyReservoir();
    float lightPdf = 0.0, pathLightPdf = 0.0;
    for (uint v = 0u; v <= r; ++v) {
        LightSample ls;
        if (!kSolvesAtX1) {
            drawLight(hasNonDeltaLobe(pathVertex(v).material), rng);  // the sample pass's light sample
            continue;
        }
        if (!sampleLight(pathVertex(v), rng, ls)) continue;
        if (candidates && reached && v == r) {
            direct = candidateFromLight(ls, pathVertex(v).position);
            lightPdf = reachPdf * (ls.pdf + lobePdfToward(pathVertex(r), ls, r >= tile.maxDepth));
        } else {
            rgb += directLightAtX1(path[0], ls);
        }
    }
    LightSample reachedLight;
    if (kSolvesAtX1 && candidates && reached && lightSampleOfPath(r, count, reachedLight)) {
        directOfPath = candidateFromLight(reachedLight, pathVertex(r).position);
        pathLightPdf = reachPdf * (reachedLight.pdf + vertices[slotBase + r].pdf);
    }
    bool storesPath = candidates && reached && (pathVertex(r).lobe & kVertexDelta) == 0u;
    bool split = storesPath && splitsAt(r + 1u, count);
    if (storesPath && count > r + 1u) indirect = indirectCandidate(r, split);
    Reservoir interfacePart = indirect;
    interfacePart.h.info = sampleKind(indirect.h);  // not rough: it may only stay
    uint first = storesPath ? r + 1u : r;
    rgb += solvePaths(first, storesPath ? first : 0u, r, count, split, rng, indirect, interfacePart);
    if (candidates) {
        float pathPdf = reachPdf * vertices[slotBase + r].pdf;
        finishCandidate(direct, lightPdf, receiver, true);
        finishCandidate(directOfPath, pathLightPdf, receiver, true);
        direct = pickOneOfTwo(direct, directOfPath, rng);
        finishCandidate(indirect, pathPdf, receiver, false);
        if (split) {
            finishCandidate(interfacePart, pathPdf, receiver, false);
            indirect = pickOneOfTwo(indirect, interfacePart, rng);
        }
        direct.h.depth = indirect.h.depth =
            receiverDepth(receiver.position, receiver.material, frame.worldFromCamera[3].xyz, g.depth);
        storeTo(currentStore(resampling, kLayerDirect), pixelIndex, direct);
        storeTo(currentStore(resampling, kLayerIndirect), pixelIndex, indirect);
    } else if (resample) {
        storeEmpty(pixelIndex);
    }
    if (resample) {
        storeMirrorTexel(resampling, pixelIndex, mirror);
        if (mirror.triangle != kInvalidIndex) markMirrorTile(resampling, frame.dispatch, pixel);
    }
    radiance[pixelIndex] = vec4(rgb, 1.0);
}
