// Ray queries on the flat BVH and the surface at a hit: the device side of engine/accel
// (flat_bvh.cpp walks the same layout on the host; accel.cpp defines the surface and the offset).

inline float3 load3(__global const float* p) {
    return vload3(0, p);
}

inline float maxComponent3(float3 v) {
    return fmax(v.x, fmax(v.y, v.z));
}

// Orthonormal frame around a unit normal (Duff et al. 2017), as core/vec.h Frame.
typedef struct {
    float3 t, b, n;
} Frame;

Frame frameAround(float3 n) {
    Frame f;
    const float sign = copysign(1.0f, n.z);
    const float a = -1.0f / (sign + n.z);
    const float c = n.x * n.y * a;
    f.t = (float3)(1.0f + sign * n.x * n.x * a, sign * c, -sign * n.x);
    f.b = (float3)(c, sign + n.y * n.y * a, -n.y);
    f.n = n;
    return f;
}

inline float3 toWorld(Frame f, float3 v) {
    return f.t * v.x + f.b * v.y + f.n * v.z;
}

inline float3 toLocal(Frame f, float3 v) {
    return (float3)(dot(v, f.t), dot(v, f.b), dot(v, f.n));
}

typedef struct {
    float t, u, v;
    uint index; // flat-BVH triangle
} Hit;

float boxEntry(__global const BvhNode* node, float3 o, float3 inverseDir, float tmin, float tmax) {
    const float3 t0 = (load3(node->lo) - o) * inverseDir;
    const float3 t1 = (load3(node->hi) - o) * inverseDir;
    const float3 near = fmin(t0, t1), far = fmax(t0, t1);
    tmin = fmax(tmin, fmax(near.x, fmax(near.y, near.z)));
    tmax = fmin(tmax, fmin(far.x, fmin(far.y, far.z)));
    return tmin <= tmax ? tmin : INFINITY;
}

#define BVH_STACK 48

// Closest hit in [0, inf); near child first, far child on the stack.
bool intersectScene(__global const BvhNode* nodes, __global const BvhTriangle* triangles,
                    float3 o, float3 d, Hit* hit) {
    const float3 inverseDir = 1.0f / d;
    float tmax = INFINITY;
    bool found = false;
    uint stack[BVH_STACK];
    int top = 0;
    uint current = 0;
    if (boxEntry(&nodes[0], o, inverseDir, 0.0f, tmax) == INFINITY) {
        return false;
    }
    for (;;) {
        __global const BvhNode* node = &nodes[current];
        bool descended = false;
        if (node->count == 0) {
            const uint left = current + 1, right = node->link;
            const float tl = boxEntry(&nodes[left], o, inverseDir, 0.0f, tmax);
            const float tr = boxEntry(&nodes[right], o, inverseDir, 0.0f, tmax);
            if (tl != INFINITY || tr != INFINITY) {
                const bool leftFirst = tl <= tr;
                current = leftFirst ? left : right;
                if ((leftFirst ? tr : tl) != INFINITY) {
                    stack[top++] = leftFirst ? right : left;
                }
                descended = true;
            }
        } else {
            const uint end = node->link + node->count;
            for (uint i = node->link; i < end; ++i) {
                __global const BvhTriangle* tri = &triangles[i];
                const float3 e1 = load3(tri->e1), e2 = load3(tri->e2);
                const float3 p = cross(d, e2);
                const float det = dot(e1, p);
                if (det == 0.0f) {
                    continue;
                }
                const float inv = 1.0f / det;
                const float3 s = o - load3(tri->v0);
                const float u = dot(s, p) * inv;
                const float3 q = cross(s, e1);
                const float v = dot(d, q) * inv;
                const float t = dot(e2, q) * inv;
                if (u >= 0.0f && v >= 0.0f && u + v <= 1.0f && t >= 0.0f && t <= tmax) {
                    tmax = t;
                    found = true;
                    hit->t = t, hit->u = u, hit->v = v, hit->index = i;
                }
            }
        }
        if (descended) {
            continue;
        }
        for (;;) {
            if (top == 0) {
                return found;
            }
            current = stack[--top];
            if (boxEntry(&nodes[current], o, inverseDir, 0.0f, tmax) != INFINITY) {
                break;
            }
        }
    }
}

typedef struct {
    float3 position;
    float3 geometricNormal; // unit, counter-clockwise front
    float3 shadingNormal;   // unit, on the geometric normal's side
    uint object;
    uint material;
} Surface;

Surface surfaceAt(__global const BvhTriangle* triangles, __global const TriangleShading* shading,
                  __global const ShapeRecord* shapes, float3 o, float3 d, Hit hit) {
    __global const BvhTriangle* tri = &triangles[hit.index];
    Surface s;
    s.position = o + d * hit.t;
    s.geometricNormal = normalize(cross(load3(tri->e1), load3(tri->e2)));
    s.shadingNormal = s.geometricNormal;
    __global const TriangleShading* record = &shading[hit.index];
    if (!record->flat) {
        const float b0 = 1.0f - hit.u - hit.v;
        const float3 ns = normalize(load3(record->normals) * b0 +
                                    load3(record->normals + 3) * hit.u +
                                    load3(record->normals + 6) * hit.v);
        if (dot(ns, ns) > 0.5f) {
            s.shadingNormal = ns;
        }
    }
    const ShapeRecord shape = shapes[tri->shape];
    s.object = shape.object;
    s.material = shape.material;
    return s;
}

// Ray origin nudged off a surface to the side of `towards` (accel.cpp offsetRayOrigin).
float3 offsetRayOrigin(float3 p, float3 ng, float3 towards) {
    const float scale = 1e-4f * fmax(1.0f, maxComponent3(fabs(p)));
    const float side = dot(ng, towards) >= 0.0f ? 1.0f : -1.0f;
    return p + ng * (side * scale);
}

// Distance along a ray to where it leaves the box, at least `minimum` (as the CPU tracer).
float exitDistance(float3 lo, float3 hi, float3 o, float3 d, float minimum) {
    float tExit = INFINITY;
    const float3 t0 = (lo - o) / d, t1 = (hi - o) / d, far = fmax(t0, t1);
    if (d.x != 0.0f) {
        tExit = fmin(tExit, far.x);
    }
    if (d.y != 0.0f) {
        tExit = fmin(tExit, far.y);
    }
    if (d.z != 0.0f) {
        tExit = fmin(tExit, far.z);
    }
    return isfinite(tExit) ? fmax(tExit, minimum) : minimum;
}
