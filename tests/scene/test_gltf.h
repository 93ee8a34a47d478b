// glTF documents built in tests: TestGltf (JSON with one binary buffer, written as .gltf with a
// base64 buffer or as GLB), a minimal PNG encoder for texture tests, and small assertions on load
// results (error messages, warnings, vectors).
#pragma once

#include "scene/gltf_loader.h"

#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <initializer_list>
#include <nlohmann/json.hpp>
#include <span>
#include <string>
#include <unistd.h>
#include <vector>

namespace ls::test {

using nlohmann::json;

inline constexpr int kFloat = 5126;
inline constexpr int kUnsignedByte = 5121;
inline constexpr int kUnsignedShort = 5123;
inline constexpr int kUnsignedInt = 5125;
inline constexpr double kSqrtHalf = 0.70710678118654752;

inline std::string base64(std::span<const uint8_t> bytes) {
    static constexpr char kAlphabet[] =
        "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    for (size_t i = 0; i < bytes.size(); i += 3) {
        const size_t n = std::min<size_t>(3, bytes.size() - i);
        uint32_t v = 0;
        for (size_t k = 0; k < 3; ++k) {
            v = v << 8 | (k < n ? bytes[i + k] : 0u);
        }
        for (size_t k = 0; k < 4; ++k) {
            out += k <= n ? kAlphabet[(v >> (18 - 6 * k)) & 63] : '=';
        }
    }
    return out;
}

template <class T> inline void append(std::vector<uint8_t>& out, const T& value) {
    const auto* p = reinterpret_cast<const uint8_t*>(&value);
    out.insert(out.end(), p, p + sizeof value);
}

inline void appendU32(std::vector<uint8_t>& out, uint32_t value) {
    append(out, value);
}

// A glTF document under construction: its JSON and one binary buffer.
class TestGltf {
public:
    json doc = {{"asset", {{"version", "2.0"}}}, {"scenes", {{{"nodes", json::array()}}}}};
    std::vector<uint8_t> bin;

    // Appends `bytes` as a new bufferView (4-byte aligned); returns its index.
    int addView(std::span<const uint8_t> bytes, size_t stride = 0) {
        bin.resize((bin.size() + 3) / 4 * 4);
        json view = {{"buffer", 0}, {"byteOffset", bin.size()}, {"byteLength", bytes.size()}};
        if (stride != 0) {
            view["byteStride"] = stride;
        }
        bin.insert(bin.end(), bytes.begin(), bytes.end());
        return push("bufferViews", view);
    }

    // An accessor of `count` elements of `type` over a new bufferView holding `values`.
    template <class T>
    int addAccessor(const std::vector<T>& values, int componentType, const std::string& type,
                    size_t count, bool normalized = false) {
        const auto* p = reinterpret_cast<const uint8_t*>(values.data());
        const int view = addView({p, values.size() * sizeof(T)});
        json accessor = {{"bufferView", view},
                         {"componentType", componentType},
                         {"type", type},
                         {"count", count}};
        if (normalized) {
            accessor["normalized"] = true;
        }
        return push("accessors", accessor);
    }

    int addVec3(const std::vector<float>& xyz) {
        return addAccessor(xyz, kFloat, "VEC3", xyz.size() / 3);
    }

    template <class T> int addIndices(const std::vector<T>& indices, int componentType) {
        return addAccessor(indices, componentType, "SCALAR", indices.size());
    }

    // A mesh of one primitive with POSITION `positions` plus the members of `primitive`.
    int addMesh(const std::vector<float>& positions, json primitive = json::object(),
                const std::string& name = "") {
        primitive["attributes"]["POSITION"] = addVec3(positions);
        json mesh = {{"primitives", {primitive}}};
        if (!name.empty()) {
            mesh["name"] = name;
        }
        return push("meshes", mesh);
    }

    int addNode(const json& node) { return push("nodes", node); }

    // A node that is a root of scene 0.
    int addRoot(const json& node) {
        const int index = addNode(node);
        doc["scenes"][0]["nodes"].push_back(index);
        return index;
    }

    int push(const std::string& array, const json& value) {
        doc[array].push_back(value);
        return static_cast<int>(doc[array].size()) - 1;
    }

    // The document as .gltf JSON with the buffer as a base64 data URI.
    std::vector<uint8_t> gltf() const {
        json out = doc;
        if (!bin.empty()) {
            out["buffers"] = {{{"byteLength", bin.size()},
                               {"uri", "data:application/octet-stream;base64," + base64(bin)}}};
        }
        return bytes(out.dump());
    }

    // The document as GLB with the buffer in the BIN chunk.
    std::vector<uint8_t> glb() const {
        json out = doc;
        std::vector<uint8_t> payload = bin;
        payload.resize((payload.size() + 3) / 4 * 4);
        if (!bin.empty()) {
            out["buffers"] = {{{"byteLength", bin.size()}}};
        }
        std::string text = out.dump();
        text.resize((text.size() + 3) / 4 * 4, ' ');
        std::vector<uint8_t> glb;
        const size_t binChunk = payload.empty() ? 0 : 8 + payload.size();
        append(glb, std::array<char, 4>{'g', 'l', 'T', 'F'});
        appendU32(glb, 2);
        appendU32(glb, static_cast<uint32_t>(20 + text.size() + binChunk));
        appendU32(glb, static_cast<uint32_t>(text.size()));
        appendU32(glb, 0x4E4F534A);
        glb.insert(glb.end(), text.begin(), text.end());
        if (!payload.empty()) {
            appendU32(glb, static_cast<uint32_t>(payload.size()));
            appendU32(glb, 0x004E4942);
            glb.insert(glb.end(), payload.begin(), payload.end());
        }
        return glb;
    }

    Scene load() const { return loadGltfMemory(gltf(), "test.gltf"); }

    static std::vector<uint8_t> bytes(const std::string& text) {
        return {text.begin(), text.end()};
    }
};

// The SceneError message of loading `bytes`; fails the test when they load.
inline std::string loadError(const std::vector<uint8_t>& bytes,
                             const std::string& name = "test.gltf") {
    try {
        loadGltfMemory(bytes, name);
    } catch (const SceneError& e) {
        return e.what();
    }
    ADD_FAILURE() << "loaded without error";
    return "";
}

inline void expectContains(const std::string& text, std::initializer_list<const char*> parts) {
    for (const char* part : parts) {
        EXPECT_NE(text.find(part), std::string::npos) << "'" << part << "' not in: " << text;
    }
    EXPECT_EQ(text.find('\n'), std::string::npos) << text;
}

inline void expectNear(Vec3 a, Vec3 b, float tolerance = 1e-5f) {
    EXPECT_NEAR(a.x, b.x, tolerance);
    EXPECT_NEAR(a.y, b.y, tolerance);
    EXPECT_NEAR(a.z, b.z, tolerance);
}

inline bool hasWarning(const Scene& scene, const std::string& part) {
    for (const std::string& warning : scene.warnings) {
        if (warning.find(part) != std::string::npos) {
            return true;
        }
    }
    return false;
}

inline const std::vector<float> kTriangle = {0, 0, 0, 1, 0, 0, 0, 1, 0};

// A minimal PNG (8-bit RGBA, uncompressed deflate) for texture tests.
inline std::vector<uint8_t> png(uint32_t width, uint32_t height, const std::vector<uint8_t>& rgba) {
    const auto crc32 = [](std::span<const uint8_t> data) {
        uint32_t crc = 0xFFFFFFFFu;
        for (const uint8_t byte : data) {
            crc ^= byte;
            for (int k = 0; k < 8; ++k) {
                crc = (crc >> 1) ^ (0xEDB88320u & (0u - (crc & 1u)));
            }
        }
        return ~crc;
    };
    const auto bigEndian = [](std::vector<uint8_t>& out, uint32_t v) {
        out.insert(out.end(), {static_cast<uint8_t>(v >> 24), static_cast<uint8_t>(v >> 16),
                               static_cast<uint8_t>(v >> 8), static_cast<uint8_t>(v)});
    };
    std::vector<uint8_t> out = {0x89, 'P', 'N', 'G', 0x0D, 0x0A, 0x1A, 0x0A};
    const auto chunk = [&](const char* type, const std::vector<uint8_t>& data) {
        bigEndian(out, static_cast<uint32_t>(data.size()));
        std::vector<uint8_t> typed(type, type + 4);
        typed.insert(typed.end(), data.begin(), data.end());
        out.insert(out.end(), typed.begin(), typed.end());
        bigEndian(out, crc32(typed));
    };
    std::vector<uint8_t> header;
    bigEndian(header, width);
    bigEndian(header, height);
    header.insert(header.end(), {8, 6, 0, 0, 0});
    chunk("IHDR", header);
    std::vector<uint8_t> raw;
    for (uint32_t y = 0; y < height; ++y) {
        raw.push_back(0); // filter: none
        raw.insert(raw.end(), rgba.begin() + y * width * 4, rgba.begin() + (y + 1) * width * 4);
    }
    uint32_t a = 1, b = 0;
    for (const uint8_t byte : raw) {
        a = (a + byte) % 65521;
        b = (b + a) % 65521;
    }
    const auto size = static_cast<uint16_t>(raw.size());
    std::vector<uint8_t> zlib = {0x78,
                                 0x01,
                                 0x01,
                                 static_cast<uint8_t>(size),
                                 static_cast<uint8_t>(size >> 8),
                                 static_cast<uint8_t>(~size),
                                 static_cast<uint8_t>(~size >> 8)};
    zlib.insert(zlib.end(), raw.begin(), raw.end());
    bigEndian(zlib, b << 16 | a);
    chunk("IDAT", zlib);
    chunk("IEND", {});
    return out;
}

// A fresh directory for files of one test.
inline std::filesystem::path tempDir(const std::string& name) {
    const auto dir = std::filesystem::temp_directory_path() /
                     ("lightscope_gltf_" + std::to_string(getpid())) / name;
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    return dir;
}

inline void writeFile(const std::filesystem::path& path, std::span<const uint8_t> bytes) {
    std::ofstream(path, std::ios::binary)
        .write(reinterpret_cast<const char*>(bytes.data()),
               static_cast<std::streamsize>(bytes.size()));
}

// A PNG texture of `width` x `height` RGBA8 texels (row 0 = top = v 0) with the given sampler
// members; returns the texture index.
inline int addPngTexture(TestGltf& t, uint32_t width, uint32_t height,
                         const std::vector<uint8_t>& rgba, const json& sampler = json::object()) {
    const int image = t.push(
        "images", {{"mimeType", "image/png"}, {"bufferView", t.addView(png(width, height, rgba))}});
    const int samplerIndex = t.push("samplers", sampler);
    return t.push("textures", {{"source", image}, {"sampler", samplerIndex}});
}

// A square in the plane y = `height`, x and z in [-half, half], front (counter-clockwise) and
// NORMAL +Y, TEXCOORD_0 u = (x + half) / (2 half) and v = (z + half) / (2 half); the members of
// `primitive` are added (material, more attributes). Returns the mesh index.
inline int addHorizontalSquare(TestGltf& t, float height, float half,
                               json primitive = json::object()) {
    const std::vector<float> positions = {-half, height, -half, -half, height, half,
                                          half,  height, half,  half,  height, -half};
    primitive["attributes"]["NORMAL"] = t.addVec3({0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1, 0});
    const std::vector<float> uvs = {0, 0, 0, 1, 1, 1, 1, 0};
    primitive["attributes"]["TEXCOORD_0"] = t.addAccessor(uvs, kFloat, "VEC2", 4);
    primitive["indices"] = t.addIndices<uint8_t>({0, 1, 2, 0, 2, 3}, kUnsignedByte);
    return t.addMesh(positions, primitive);
}

// Rotation (x, y, z, w) that turns local -Z (where glTF lights and cameras look) to -Y.
inline const json kLookDown = {-0.70710678, 0, 0, 0.70710678};

// A KHR_lights_punctual directional light of `lux` shining straight down, on a root node.
inline void addSunStraightDown(TestGltf& t, float lux) {
    t.doc["extensionsUsed"].push_back("KHR_lights_punctual");
    t.doc["extensions"]["KHR_lights_punctual"]["lights"].push_back(
        {{"type", "directional"}, {"intensity", lux}});
    const int light =
        static_cast<int>(t.doc["extensions"]["KHR_lights_punctual"]["lights"].size()) - 1;
    t.addRoot(
        {{"rotation", kLookDown}, {"extensions", {{"KHR_lights_punctual", {{"light", light}}}}}});
}

} // namespace ls::test
