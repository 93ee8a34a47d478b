// Philox 4x32-10 (Salmon et al. 2011): a counter-based generator, so the numbers of photon i of
// pass p depend only on (seed, p, i, draw) and never on work-group size or device count.

typedef struct {
    uint2 key;
    uint4 counter; // x: photon, y: pass, z: block of four draws
    float4 block;
    int used;
} Philox;

inline uint mulhilo(uint a, uint b, uint* hi) {
    *hi = mul_hi(a, b);
    return a * b;
}

uint4 philox4x32_10(uint4 c, uint2 k) {
    for (int round = 0; round < 10; ++round) {
        uint hi0, hi1;
        const uint lo0 = mulhilo(0xD2511F53u, c.x, &hi0);
        const uint lo1 = mulhilo(0xCD9E8D57u, c.z, &hi1);
        c = (uint4)(hi1 ^ c.y ^ k.x, lo1, hi0 ^ c.w ^ k.y, lo0);
        k += (uint2)(0x9E3779B9u, 0xBB67AE85u);
    }
    return c;
}

Philox philoxStream(ulong seed, uint pass, uint photon) {
    Philox r;
    r.key = (uint2)((uint)seed, (uint)(seed >> 32));
    r.counter = (uint4)(photon, pass, 0u, 0x4C53u);
    r.used = 4;
    return r;
}

// Uniform in [0, 1) with 24 bits, as the CPU generator's uniform().
float uniform01(Philox* r) {
    if (r->used == 4) {
        const uint4 bits = philox4x32_10(r->counter, r->key) >> 8;
        r->block = convert_float4(bits) * 0x1p-24f;
        r->counter.z += 1u;
        r->used = 0;
    }
    const float u = r->used == 0 ? r->block.x
                    : r->used == 1 ? r->block.y
                    : r->used == 2 ? r->block.z
                                   : r->block.w;
    r->used += 1;
    return u;
}
