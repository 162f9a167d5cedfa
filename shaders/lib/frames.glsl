// Polarization frames of beams (docs/physics/coherence_and_gratings.md, "Frames").
//
// A beam's frame is its unit propagation direction d and one unit transverse tangent t
// (t ⟂ d). The bitangent b = d × t completes the right-handed triad (t, b, d):
// t × b = d. Stokes S1 is measured relative to t (S1 > 0: more power polarized along t
// than along b); the Coherence matrix D is expressed in the (t, b) coordinates.
//
// Rotation sign: an angle ψ about d is positive by the right-hand rule (thumb along d),
// i.e. it turns t toward b. Seen by an observer looking into the oncoming beam, positive
// ψ is counterclockwise.
#ifndef HUYGENS_FRAMES_GLSL
#define HUYGENS_FRAMES_GLSL

struct BeamFrame {
    vec3 direction;  // unit propagation direction d
    vec3 tangent;    // unit transverse axis t, t ⟂ d
};

vec3 frameBitangent(BeamFrame frame) { return cross(frame.direction, frame.tangent); }

// Some unit vector ⟂ direction (deterministic). Branch-free orthonormal basis from the
// direction's z sign s: a = −1/(s + z), t = (1 + s x² a, s x y a, −s x).
vec3 perpendicularTangent(vec3 direction) {
    float s = direction.z >= 0.0 ? 1.0 : -1.0;
    float a = -1.0 / (s + direction.z);
    return vec3(1.0 + s * direction.x * direction.x * a, s * direction.x * direction.y * a,
                -s * direction.x);
}

BeamFrame beamFrame(vec3 direction) {
    BeamFrame frame;
    frame.direction = direction;
    frame.tangent = perpendicularTangent(direction);
    return frame;
}

// `tangent` made transverse to `direction` (Gram–Schmidt); perpendicularTangent when
// tangent is (nearly) parallel to direction.
vec3 transverseTangent(vec3 direction, vec3 tangent) {
    vec3 t = tangent - dot(tangent, direction) * direction;
    float length2 = dot(t, t);
    return length2 > 1e-12 ? t * inversesqrt(length2) : perpendicularTangent(direction);
}

// Signed angle ψ that turns fromTangent into toTangent about `direction` (both are first
// made transverse). Right-handed about the propagation direction: ψ > 0 turns t toward
// b = d × t. In (−π, π].
float frameRotationAngle(vec3 direction, vec3 fromTangent, vec3 toTangent) {
    vec3 from = transverseTangent(direction, fromTangent);
    vec3 to = transverseTangent(direction, toTangent);
    return atan(dot(cross(from, to), direction), dot(from, to));
}

// (cos ψ, sin ψ) of frameRotationAngle, without the angle: no atan, and no cos and sin
// for its users (lavapipe evaluates each as a polynomial of dozens of instructions).
vec2 frameRotation(vec3 direction, vec3 fromTangent, vec3 toTangent) {
    vec3 from = transverseTangent(direction, fromTangent);
    vec3 to = transverseTangent(direction, toTangent);
    vec2 cs = vec2(dot(from, to), dot(cross(from, to), direction));
    float length2 = dot(cs, cs);
    return length2 > 0.0 ? cs * inversesqrt(length2) : vec2(1.0, 0.0);
}

// The frame turned by ψ about its direction: t' = cos ψ t + sin ψ b.
BeamFrame rotateBeamFrame(BeamFrame frame, float psi_rad) {
    BeamFrame rotated;
    rotated.direction = frame.direction;
    rotated.tangent = cos(psi_rad) * frame.tangent + sin(psi_rad) * frameBitangent(frame);
    return rotated;
}

// The s axis of an interface event: s = normalize(ωi × n), ⟂ to the plane of incidence.
// At normal incidence the plane is undefined and every transverse axis is an s axis:
// keep the beam's own tangent (made transverse), so the event rotates nothing. The sign
// of n does not matter to its users: flipping s is a rotation by π, which leaves (S1, S2)
// (rotated by 2π) and D (Rᵀ D R with R = −I) unchanged.
vec3 interfaceSAxis(vec3 incident, vec3 normal, vec3 beamTangent) {
    vec3 s = cross(incident, normal);
    float length2 = dot(s, s);
    return length2 > 1e-12 ? s * inversesqrt(length2) : transverseTangent(incident, beamTangent);
}

// The incident beam's s/p frame: tangent s, bitangent p_i = ωi × s (in the plane of
// incidence).
BeamFrame interfaceIncidentFrame(vec3 incident, vec3 normal, vec3 beamTangent) {
    BeamFrame frame;
    frame.direction = incident;
    frame.tangent = interfaceSAxis(incident, normal, beamTangent);
    return frame;
}

// The reflected or refracted beam's frame: the same s axis (⟂ to the plane of incidence,
// which contains the outgoing direction), bitangent p_o = ωo × s. For an outgoing
// direction off the plane of incidence (a conical grating order) s is made transverse.
BeamFrame interfaceOutgoingFrame(vec3 outgoing, vec3 sAxis) {
    BeamFrame frame;
    frame.direction = outgoing;
    frame.tangent = transverseTangent(outgoing, sAxis);
    return frame;
}

#endif
