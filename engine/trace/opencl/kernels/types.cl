// Records shared with the host, byte for byte (engine/trace/opencl/device_scene.h and
// engine/accel/flat_bvh.h): only scalars and float arrays, so host and device lay them out alike.

typedef struct {
    float lo[3];
    uint link; // interior: right child (the left one follows); leaf: first triangle
    float hi[3];
    uint count; // 0 = interior
} BvhNode;

typedef struct {
    float v0[3];
    uint shape;
    float e1[3];
    uint triangle;
    float e2[3];
    uint padding;
} BvhTriangle;

// Vertex normals of a flat-BVH triangle turned to its front; flat = all equal the face normal.
typedef struct {
    float normals[9];
    uint flat;
} TriangleShading;

typedef struct {
    uint object;
    uint material;
} ShapeRecord;

#define MATERIAL_THIN_WALLED 1u

typedef struct {
    float baseColor[3];
    float metallic;
    float roughness;
    float transmission;
    float ior;
    uint flags;
} MaterialRecord;

#define EMITTER_POINT 0u
#define EMITTER_SPOT 1u
#define EMITTER_DIRECTIONAL 2u
#define EMITTER_TRIANGLE 3u
#define EMITTER_UNIFORM_ENVIRONMENT 4u

// Point, spot: p0 = position, normal = axis. Directional: p0 = disc centre, e1/e2 = disc axes
// scaled by its radius, normal = direction. Triangle: corner, edges, unit front normal.
// Uniform environment: p0 = the scene's centre, e1.x = the radius of its bounding sphere.
// power: the photon flux (W) when this emitter is the only one, before the pick probability.
typedef struct {
    float p0[3];
    uint type;
    float e1[3];
    uint light;
    float e2[3];
    uint object;
    float normal[3];
    uint doubleSided;
    float power[3];
    float pick; // probability of choosing this emitter
    float cosOuter;
    float rimWidth; // spots: the falloff's rim in cos theta (light_sampler.h spotRimWidth)
    float cdf; // cumulative pick probability up to and including this emitter
    float padding;
} EmitterRecord;

// engine/trace/photon_path.h PathVertex.
typedef struct {
    float position[3];
    uint object;
    float flux[3];
    uint photon;
    ulong history;
    uint light; // LightId, 32 bits
    uchar depth;
    uchar end;
} PathVertex;

#define NO_ID 0xFFFFFFFFu
#define PATH_CONTINUES 0
#define PATH_ESCAPED 1
#define PATH_ABSORBED 2
#define PATH_TRUNCATED 3

#define EVENT_NONE 0u
#define EVENT_EMISSION 1u
#define EVENT_DIFFUSE 2u
#define EVENT_GLOSSY 3u
#define EVENT_SPECULAR 4u
#define EVENT_TRANSMISSION 5u

#define PI_F 3.14159265358979323846f
#define INV_PI_F (1.0f / PI_F)
