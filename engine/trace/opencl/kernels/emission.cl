// Photon emission on the device, as engine/trace/light_sampler.cpp: an emitter picked by power
// (the host's cumulative table), then a point light isotropically, a spot light in its outer cone
// with the glTF falloff, a directional light from a disc covering the scene, an emissive triangle
// uniformly over its area with cosine-distributed directions, a uniform environment from every
// direction through a disc covering the scene (environment_light.cpp with a map of one colour).
// Six uniform numbers, same roles.

typedef struct {
    float3 origin;
    float3 direction;
    float3 flux;
    float3 surfaceNormal; // zero for punctual lights
    uint light;
    uint object;
} Emission;

uint pickEmitter(__global const EmitterRecord* emitters, uint count, float u) {
    uint lo = 0, hi = count - 1;
    while (lo < hi) {
        const uint mid = (lo + hi) / 2;
        if (u < emitters[mid].cdf) {
            hi = mid;
        } else {
            lo = mid + 1;
        }
    }
    return lo;
}

float3 uniformSphere(float u1, float u2) {
    const float z = 1.0f - 2.0f * u1;
    const float r = sqrt(fmax(0.0f, 1.0f - z * z));
    const float phi = 2.0f * PI_F * u2;
    return (float3)(r * cos(phi), r * sin(phi), z);
}

float3 uniformCone(float u1, float u2, float cosMax) {
    const float z = 1.0f - u1 * (1.0f - cosMax);
    const float r = sqrt(fmax(0.0f, 1.0f - z * z));
    const float phi = 2.0f * PI_F * u2;
    return (float3)(r * cos(phi), r * sin(phi), z);
}

// light_sampler.cpp spotAttenuation: linear in the cosine across the rim, then squared.
float spotFalloff(__global const EmitterRecord* e, float cosTheta) {
    if (!(e->rimWidth > 0.0f)) {
        return cosTheta >= e->cosOuter ? 1.0f : 0.0f;
    }
    const float t = clamp((cosTheta - e->cosOuter) / e->rimWidth, 0.0f, 1.0f);
    return t * t;
}

Emission emit(__global const EmitterRecord* emitters, uint emitterCount, const float u[6]) {
    __global const EmitterRecord* e = &emitters[pickEmitter(emitters, emitterCount, u[0])];
    Emission out;
    out.light = e->light;
    out.object = e->object;
    out.surfaceNormal = (float3)(0.0f);
    out.flux = load3(e->power);
    const float3 p0 = load3(e->p0), axis = load3(e->normal);
    switch (e->type) {
    case EMITTER_POINT:
        out.origin = p0;
        out.direction = uniformSphere(u[1], u[2]);
        break;
    case EMITTER_SPOT: {
        const float3 coneDir = uniformCone(u[1], u[2], e->cosOuter);
        out.origin = p0;
        out.direction = toWorld(frameAround(axis), coneDir);
        out.flux *= spotFalloff(e, coneDir.z);
        break;
    }
    case EMITTER_DIRECTIONAL: {
        const float r = sqrt(u[1]), phi = 2.0f * PI_F * u[2];
        out.origin = p0 + load3(e->e1) * (r * cos(phi)) + load3(e->e2) * (r * sin(phi));
        out.direction = axis;
        break;
    }
    case EMITTER_UNIFORM_ENVIRONMENT: {
        // Arriving from `towards`, uniform over the sphere; the disc faces it outside the
        // scene's bounding sphere.
        const float3 towards = uniformSphere(u[1], u[2]);
        const float radius = e->e1[0];
        const Frame frame = frameAround(towards);
        const float r = sqrt(u[3]) * radius, phi = 2.0f * PI_F * u[4];
        out.origin = p0 + towards * (1.01f * radius) + frame.t * (r * cos(phi)) +
                     frame.b * (r * sin(phi));
        out.direction = -towards;
        break;
    }
    default: {
        const float s = sqrt(u[1]);
        const float b1 = 1.0f - s, b2 = u[2] * s;
        out.origin = p0 + load3(e->e1) * b1 + load3(e->e2) * b2;
        out.surfaceNormal = e->doubleSided && u[5] < 0.5f ? -axis : axis;
        out.direction = toWorld(frameAround(out.surfaceNormal), cosineHemisphere(u[3], u[4]));
        break;
    }
    }
    out.flux /= e->pick;
    return out;
}
