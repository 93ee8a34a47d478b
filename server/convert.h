// Conversions between the API's messages and enums and the engine's types. Requests are validated
// here: NaN, out-of-range or inconsistent fields and enum numbers the API does not define raise
// INVALID_ARGUMENT naming the field, and what the server's limits forbid raises
// RESOURCE_EXHAUSTED naming the limit. The engine never sees a gRPC type.
#pragma once

#include "falsecolour/false_colour.h"
#include "image/image_codec.h"
#include "inspect/light_paths.h"
#include "lightscope/v1/scenes.pb.h"
#include "lightscope/v1/sessions.pb.h"
#include "server/options.h"
#include "server/scene_store.h"
#include "server/session.h"
#include "session/live_session.h"

#include <functional>

namespace ls::server {

Vec3 fromProto(const pb::Vec3& v, const std::string& field); // throws unless finite
Rgb fromProto(const pb::Rgb& v, const std::string& field);
void toProto(Vec3 v, pb::Vec3& out);
void toProto(Rgb v, pb::Rgb& out);

Camera cameraFromProto(const pb::Camera& camera, const std::string& field);
void toProto(const Camera& camera, pb::Camera& out);

// Where the file a session's settings name (an environment map) is stored: the path of one of
// the session's scene's files from the path it was uploaded with (SceneStore::sceneFile).
using SceneFileLookup = std::function<std::string(const std::string& uploadedPath)>;

// The lookup for the environment map of a session of the stored scene `sceneId`.
SceneFileLookup mapLookup(const SceneStore& store, const std::string& sceneId);

// The engine settings and the request with its defaults filled in.
std::pair<RenderSettings, pb::RenderSettings> settingsFromProto(const pb::RenderSettings& settings,
                                                                const Scene& scene,
                                                                const Limits& limits,
                                                                const SceneFileLookup& sceneFile);

Selection selectionFromProto(const pb::Selection& selection, const Scene& scene,
                             const std::string& field);
ProbeDefinition probeFromProto(const pb::ProbeDefinition& probe, const Scene& scene);
VolumeDefinition volumeFromProto(const pb::VolumeDefinition& volume, const Scene& scene,
                                 const Limits& limits);
EmitterDefinition emitterFromProto(const pb::EmitterDefinition& emitter, const Scene& scene,
                                   const Limits& limits);
SceneEdits editsFromProto(const pb::EditSceneRequest& request);

// The API's enums as the engine's: UNSPECIFIED gives the default the .proto documents, a number
// the API does not define throws INVALID_ARGUMENT "<field>: unknown value <n>".
bool falseColourFromProto(pb::FrameKind kind, const std::string& field); // else beauty
ImageEncoding encodingFromProto(pb::FrameEncoding encoding, const std::string& field);
FalseColourQuantity quantityFromProto(pb::FalseColourQuantity quantity, const std::string& field);
ColourMapId colourMapFromProto(pb::ColourMap map, const std::string& field);
ClusterBy clusterByFromProto(pb::ClusterBy by, const std::string& field);

// The engine's enums as the API's.
pb::FrameEncoding toProto(ImageEncoding encoding);
pb::LightType toProto(LightType type);
pb::InteractionEvent toProto(Event event); // Event::None: the probe a light path ends at
pb::ToolKind toProto(ToolKind kind);

// What a parsed scene holds (triangles, bounds, objects, lights, materials, cameras, warnings):
// the part of a SceneInfo that the store keeps beside the files, so that listing scenes needs no
// parsing.
pb::SceneInfo sceneSummary(const Scene& scene);
// The summary with the stored scene's id, name, files and upload time.
void toProto(const StoredScene& scene, pb::SceneInfo& out);
void toProto(const SessionProgress& progress, uint64_t sceneVersion, pb::Progress& out);

} // namespace ls::server
