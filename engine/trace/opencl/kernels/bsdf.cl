// The lobes of engine/shading/bsdf.cpp on the device: Lambert diffuse, GGX glossy metal with
// visible-normal sampling, perfect mirror, smooth Fresnel dielectric (solid or thin-walled), and
// the stochastic lobe choice. Same formulas, same random-number use.

#define LOBE_DIFFUSE 0
#define LOBE_GLOSSY 1
#define LOBE_MIRROR 2
#define LOBE_DIELECTRIC 3
#define MIRROR_ROUGHNESS 0.08f

typedef struct {
    float3 baseColor;
    float metallic, roughness, transmission, ior;
    bool thinWalled;
} Shading;

Shading shadingOf(__global const MaterialRecord* m) {
    Shading p;
    p.baseColor = load3(m->baseColor);
    p.metallic = m->metallic;
    p.roughness = m->roughness;
    p.transmission = m->transmission;
    p.ior = m->ior;
    p.thinWalled = (m->flags & MATERIAL_THIN_WALLED) != 0;
    return p;
}

int chooseLobe(const Shading* p, float u) {
    if (u < p->transmission) {
        return LOBE_DIELECTRIC;
    }
    const float rest = (u - p->transmission) / fmax(1e-6f, 1.0f - p->transmission);
    if (rest < p->metallic) {
        return p->roughness < MIRROR_ROUGHNESS ? LOBE_MIRROR : LOBE_GLOSSY;
    }
    return LOBE_DIFFUSE;
}

inline float3 reflect3(float3 w, float3 n) {
    return n * (2.0f * dot(w, n)) - w;
}

float3 cosineHemisphere(float u1, float u2) {
    const float r = sqrt(u1);
    const float phi = 2.0f * PI_F * u2;
    return (float3)(r * cos(phi), r * sin(phi), sqrt(fmax(0.0f, 1.0f - u1)));
}

float3 schlick(float3 f0, float cosTheta) {
    const float m = clamp(1.0f - cosTheta, 0.0f, 1.0f);
    const float m5 = (m * m) * (m * m) * m;
    return f0 + ((float3)(1.0f) - f0) * m5;
}

float ggxG1(float3 w, float alpha) {
    const float cos2 = w.z * w.z;
    if (cos2 >= 1.0f) {
        return 1.0f;
    }
    const float tan2 = (1.0f - cos2) / fmax(cos2, 1e-12f);
    return 1.0f / (1.0f + 0.5f * (-1.0f + sqrt(1.0f + alpha * alpha * tan2)));
}

float3 sampleGgxVisibleNormal(float3 wo, float alpha, float u1, float u2) {
    const float3 vh = normalize((float3)(alpha * wo.x, alpha * wo.y, wo.z));
    const float lensq = vh.x * vh.x + vh.y * vh.y;
    const float3 t1 = lensq > 0.0f ? (float3)(-vh.y, vh.x, 0.0f) / sqrt(lensq)
                                   : (float3)(1.0f, 0.0f, 0.0f);
    const float3 t2 = cross(vh, t1);
    const float r = sqrt(u1);
    const float phi = 2.0f * PI_F * u2;
    const float p1 = r * cos(phi);
    const float s = 0.5f * (1.0f + vh.z);
    const float p2 = (1.0f - s) * sqrt(fmax(0.0f, 1.0f - p1 * p1)) + s * r * sin(phi);
    const float3 nh = t1 * p1 + t2 * p2 + vh * sqrt(fmax(0.0f, 1.0f - p1 * p1 - p2 * p2));
    return normalize((float3)(alpha * nh.x, alpha * nh.y, fmax(1e-6f, nh.z)));
}

float fresnelDielectric(float cosIncident, float eta) {
    cosIncident = clamp(cosIncident, 0.0f, 1.0f);
    const float sin2T = eta * eta * (1.0f - cosIncident * cosIncident);
    if (sin2T >= 1.0f) {
        return 1.0f;
    }
    const float cosT = sqrt(1.0f - sin2T);
    const float rs = (eta * cosIncident - cosT) / (eta * cosIncident + cosT);
    const float rp = (cosIncident - eta * cosT) / (cosIncident + eta * cosT);
    return 0.5f * (rs * rs + rp * rp);
}

typedef struct {
    float3 wi;
    float3 weight; // f |cos| / pdf
    uint event;
} LobeSample;

inline bool sameSide(const Surface* s, float3 a, float3 b) {
    return dot(a, s->geometricNormal) * dot(b, s->geometricNormal) > 0.0f;
}

bool sampleLobe(int lobe, const Shading* p, const Surface* s, float3 wo, float u1, float u2,
                float u3, LobeSample* out) {
    const float3 n = dot(wo, s->geometricNormal) >= 0.0f ? s->shadingNormal : -s->shadingNormal;
    switch (lobe) {
    case LOBE_DIFFUSE:
        out->wi = toWorld(frameAround(n), cosineHemisphere(u1, u2));
        out->weight = p->baseColor;
        out->event = EVENT_DIFFUSE;
        return sameSide(s, wo, out->wi);
    case LOBE_MIRROR:
        out->wi = reflect3(wo, n);
        out->weight = schlick(p->baseColor, fabs(dot(wo, n)));
        out->event = EVENT_SPECULAR;
        return sameSide(s, wo, out->wi);
    case LOBE_GLOSSY: {
        const Frame frame = frameAround(n);
        const float3 woLocal = toLocal(frame, wo);
        if (woLocal.z <= 0.0f) {
            return false;
        }
        const float alpha = fmax(p->roughness * p->roughness, 1e-4f);
        const float3 h = sampleGgxVisibleNormal(woLocal, alpha, u1, u2);
        const float3 wiLocal = reflect3(woLocal, h);
        if (wiLocal.z <= 0.0f) {
            return false;
        }
        out->wi = toWorld(frame, wiLocal);
        out->weight = schlick(p->baseColor, dot(woLocal, h)) * ggxG1(wiLocal, alpha);
        out->event = EVENT_GLOSSY;
        return sameSide(s, wo, out->wi);
    }
    default: {
        const bool entering = dot(wo, s->geometricNormal) > 0.0f;
        const float eta = entering ? 1.0f / p->ior : p->ior;
        const float cosI = fabs(dot(wo, n));
        if (u3 < fresnelDielectric(cosI, eta)) {
            out->wi = reflect3(wo, n);
            out->weight = (float3)(1.0f);
            out->event = EVENT_SPECULAR;
            return true;
        }
        if (p->thinWalled) {
            out->wi = -wo;
        } else {
            const float sin2T = eta * eta * (1.0f - cosI * cosI);
            const float cosT = sqrt(fmax(0.0f, 1.0f - sin2T));
            out->wi = normalize(-wo * eta + n * (eta * cosI - cosT));
        }
        out->weight = p->baseColor;
        out->event = EVENT_TRANSMISSION;
        return true;
    }
    }
}

// The event recorded at an interaction: the sampled lobe's, or the chosen lobe's when absorbed.
uint lobeEvent(int lobe, const LobeSample* s) {
    if (s->event != EVENT_NONE) {
        return s->event;
    }
    const uint events[4] = {EVENT_DIFFUSE, EVENT_GLOSSY, EVENT_SPECULAR, EVENT_TRANSMISSION};
    return events[lobe];
}
