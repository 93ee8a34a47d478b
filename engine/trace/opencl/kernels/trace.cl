// The photon tracing kernel: one work item per photon, the CPU tracer's loop
// (engine/trace/embree/cpu_photon_tracer.cpp) with its interactions, Russian roulette, enriched
// vertices and energy bookkeeping. Each photon writes its path vertices to its own slots
// (maxDepth + 1 of them), its vertex count and its energy tally (five RGB sums).

typedef struct {
    float3 emitted, absorbed, escaped, truncated, roulette;
} Tally;

inline ulong pushEvent(ulong history, uint event) {
    const ulong length = history >> 56;
    const ulong events = ((history << 4) | (ulong)event) & ((1ul << 56) - 1ul);
    return events | ((length < 255ul ? length + 1ul : 255ul) << 56);
}

inline void writeVertex(__global PathVertex* v, float3 position, uint object, float3 flux,
                        uint photon, ulong history, uint light, int depth, uchar end) {
    vstore3(position, 0, v->position);
    v->object = object;
    vstore3(flux, 0, v->flux);
    v->photon = photon;
    v->history = history;
    v->light = light;
    v->depth = (uchar)depth;
    v->end = end;
}

__kernel void tracePhotons(__global const BvhNode* nodes, __global const BvhTriangle* triangles,
                           __global const TriangleShading* shading,
                           __global const ShapeRecord* shapes,
                           __global const MaterialRecord* materials,
                           __global const EmitterRecord* emitters, uint emitterCount,
                           ulong seed, uint pass, uint firstPhoton, uint photonCount,
                           float photonShare, int maxDepth, int rouletteStartDepth,
                           float4 escapeLo, float4 escapeHi, __global PathVertex* vertices,
                           __global uint* vertexCounts, __global float* tallies) {
    const uint slot = get_global_id(0);
    if (slot >= photonCount) {
        return;
    }
    const uint photon = firstPhoton + slot;
    Philox rng = philoxStream(seed, pass, photon);
    float u[6];
    for (int i = 0; i < 6; ++i) {
        u[i] = uniform01(&rng);
    }
    const Emission emission = emit(emitters, emitterCount, u);
    __global PathVertex* out = vertices + (size_t)slot * (size_t)(maxDepth + 1);
    Tally tally = {(float3)(0.0f), (float3)(0.0f), (float3)(0.0f), (float3)(0.0f),
                   (float3)(0.0f)};

    float3 flux = emission.flux * photonShare;
    ulong history = pushEvent(0ul, EVENT_EMISSION);
    writeVertex(out, emission.origin, emission.object, flux, photon, history, emission.light, 0,
                PATH_CONTINUES);
    tally.emitted = flux;

    float3 origin = emission.origin, dir = emission.direction;
    if (emission.object != NO_ID) {
        origin = offsetRayOrigin(origin, emission.surfaceNormal, dir);
    }
    int depth = 1;
    for (;; ++depth) {
        Hit hit;
        if (!intersectScene(nodes, triangles, origin, dir, &hit)) {
            // Past the box by the reach in escapeHi.w, as on the CPU (photon_escape.h).
            const float far = exitDistance(escapeLo.xyz, escapeHi.xyz, origin, dir, 0.0f) + escapeHi.w;
            writeVertex(out + depth, origin + dir * far, NO_ID, flux, photon, history,
                        emission.light, depth, PATH_ESCAPED);
            tally.escaped += flux;
            break;
        }
        const Surface s = surfaceAt(triangles, shading, shapes, origin, dir, hit);
        const Shading params = shadingOf(&materials[s.material]);
        const int lobe = chooseLobe(&params, uniform01(&rng));
        LobeSample bs;
        bs.event = EVENT_NONE;
        bs.weight = (float3)(0.0f);
        const float u1 = uniform01(&rng), u2 = uniform01(&rng), u3 = uniform01(&rng);
        const bool scattered = sampleLobe(lobe, &params, &s, -dir, u1, u2, u3, &bs);
        history = pushEvent(history, lobeEvent(lobe, &bs));
        if (!scattered || !(maxComponent3(bs.weight) > 0.0f)) {
            writeVertex(out + depth, s.position, s.object, flux, photon, history,
                        emission.light, depth, PATH_ABSORBED);
            tally.absorbed += flux;
            break;
        }
        if (depth >= maxDepth) {
            writeVertex(out + depth, s.position, s.object, flux, photon, history,
                        emission.light, depth, PATH_TRUNCATED);
            tally.truncated += flux;
            break;
        }
        const float3 scatteredFlux = flux * bs.weight;
        tally.absorbed += flux - scatteredFlux;
        float survive = 1.0f;
        if (depth >= rouletteStartDepth) {
            survive = fmin(1.0f, maxComponent3(scatteredFlux) / maxComponent3(flux));
        }
        if (uniform01(&rng) >= survive) {
            writeVertex(out + depth, s.position, s.object, flux, photon, history,
                        emission.light, depth, PATH_ABSORBED);
            tally.roulette += scatteredFlux;
            break;
        }
        writeVertex(out + depth, s.position, s.object, flux, photon, history, emission.light,
                    depth, PATH_CONTINUES);
        flux = scatteredFlux / survive;
        tally.roulette += scatteredFlux - flux;
        origin = offsetRayOrigin(s.position, s.geometricNormal, bs.wi);
        dir = bs.wi;
    }
    vertexCounts[slot] = (uint)(depth + 1);
    __global float* t = tallies + (size_t)slot * 15;
    vstore3(tally.emitted, 0, t);
    vstore3(tally.absorbed, 1, t);
    vstore3(tally.escaped, 2, t);
    vstore3(tally.truncated, 3, t);
    vstore3(tally.roulette, 4, t);
}
