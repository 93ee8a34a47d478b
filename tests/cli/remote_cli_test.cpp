// The remote subcommands of `lightscope` against a real `lightscope-server` process: uploads are
// content-addressed (the same file twice is the same 64-hex scene id) and a .gltf carries its
// external buffer by its path relative to the scene; a session of 3 iterations watched to its end
// writes valid 32 x 32 PNG frames and tool results; a probe's light paths have shares in
// (0, 100] %; exports have the promised sizes; the API's enums are typed and printed as the same
// words as before; errors give exit 1 with the gRPC status name; a server with a token file
// refuses calls without the right token.
#include "cli/cli_process.h"
#include "core/sha256.h"
#include "server/server_process.h"

#include <cstdlib>
#include <fstream>
#include <gtest/gtest.h>
#include <memory>
#include <nlohmann/json.hpp>
#include <regex>

namespace ls {
namespace {

namespace fs = std::filesystem;
using test::CommandResult;
using test::readText;
using test::ServerProcess;

// One server for the suite (the token test starts its own).
class RemoteCli : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        ::unsetenv("LIGHTSCOPE_SERVER");
        ::unsetenv("LIGHTSCOPE_TOKEN");
        server_ = std::make_unique<ServerProcess>(std::vector<std::string>{"--threads", "2"});
        dir_ = test::tempDir() / "remote";
        fs::remove_all(dir_);
        fs::create_directories(dir_);
        const CommandResult demo = test::lightscope("demo-scene -o " + (dir_ / "x.glb").string());
        ASSERT_EQ(demo.status, 0) << demo.output;
    }
    static void TearDownTestSuite() { server_.reset(); }

    // `lightscope ARGS --server ADDRESS` against the suite's server.
    static CommandResult remote(const std::string& arguments) {
        return test::lightscope(arguments + " --server " + server_->address());
    }

    // The first capture group of `pattern` in the output, or "" (with a test failure).
    static std::string capture(const CommandResult& run, const std::string& pattern) {
        std::smatch m;
        if (!std::regex_search(run.output, m, std::regex(pattern))) {
            ADD_FAILURE() << "no match for " << pattern << " in:\n" << run.output;
            return "";
        }
        return m[1];
    }

    static std::string uploadDemo() {
        const CommandResult run = remote("upload " + (dir_ / "x.glb").string());
        EXPECT_EQ(run.status, 0) << run.output;
        return capture(run, "scene ([0-9a-f]+)\\n");
    }

    static inline std::unique_ptr<ServerProcess> server_;
    static inline fs::path dir_;
};

uint32_t bigEndian32(const std::string& bytes, size_t at) {
    return uint32_t(uint8_t(bytes[at])) << 24 | uint32_t(uint8_t(bytes[at + 1])) << 16 |
           uint32_t(uint8_t(bytes[at + 2])) << 8 | uint32_t(uint8_t(bytes[at + 3]));
}

TEST_F(RemoteCli, UploadIsContentAddressedAndListsTheScene) {
    const std::string id = uploadDemo();
    ASSERT_EQ(id.size(), 64u) << "a SHA-256 in hex";
    const std::string fileSha = sha256Hex(readText(dir_ / "x.glb"));
    EXPECT_EQ(id, sha256Hex(std::string("x.glb") + '\0' + fileSha + '\0'))
        << "SHA-256 over the files' paths and checksums";
    EXPECT_EQ(uploadDemo(), id) << "the same file twice is the same scene";

    const CommandResult list = remote("scenes");
    EXPECT_EQ(list.status, 0) << list.output;
    EXPECT_NE(list.output.find(id), std::string::npos) << list.output;
    const CommandResult show = remote("scenes show " + id);
    EXPECT_EQ(show.status, 0) << show.output;
    EXPECT_NE(show.output.find("area_light"), std::string::npos) << show.output;
    EXPECT_NE(show.output.find("triangles: "), std::string::npos) << show.output;
    EXPECT_NE(show.output.find(" W"), std::string::npos) << "light power with its unit";
    // The demo's glass sphere is solid (KHR_materials_volume): the extension line says so.
    EXPECT_NE(show.output.find("solid, attenuation (0, 0, 0) 1/m"), std::string::npos)
        << show.output;
}

// Splits a GLB into a .gltf whose buffer is the external file `binPath` (relative to the .gltf).
void writeGltfWithExternalBuffer(const std::string& glb, const fs::path& gltf,
                                 const std::string& binPath) {
    const auto le32 = [&](size_t at) {
        return uint32_t(uint8_t(glb[at])) | uint32_t(uint8_t(glb[at + 1])) << 8 |
               uint32_t(uint8_t(glb[at + 2])) << 16 | uint32_t(uint8_t(glb[at + 3])) << 24;
    };
    const uint32_t jsonLength = le32(12);
    nlohmann::json json = nlohmann::json::parse(glb.substr(20, jsonLength));
    const size_t bin = 20 + jsonLength;
    json["buffers"][0]["uri"] = binPath;
    fs::create_directories((gltf.parent_path() / binPath).parent_path());
    std::ofstream(gltf) << json.dump();
    std::ofstream(gltf.parent_path() / binPath, std::ios::binary) << glb.substr(bin + 8, le32(bin));
}

TEST_F(RemoteCli, GltfUploadCarriesItsExternalFilesRelativeToTheScene) {
    const fs::path gltf = dir_ / "split" / "room.gltf";
    writeGltfWithExternalBuffer(readText(dir_ / "x.glb"), gltf, "buffers/room.bin");
    const CommandResult run = remote("upload " + gltf.string() + " " +
                                     (gltf.parent_path() / "buffers/room.bin").string());
    ASSERT_EQ(run.status, 0) << run.output;
    EXPECT_NE(run.output.find("buffers/room.bin"), std::string::npos) << run.output;
    EXPECT_NE(run.output.find("glass_sphere"), std::string::npos) << run.output;
    const CommandResult alone = remote("upload " + gltf.string());
    EXPECT_EQ(alone.status, 1);
    EXPECT_NE(alone.output.find("error: INVALID_ARGUMENT"), std::string::npos) << alone.output;
}

TEST_F(RemoteCli, WatchedSessionWritesPngFramesAndToolResults) {
    const std::string scene = uploadDemo();
    const CommandResult create = remote(
        "sessions create " + scene + " --max-iterations 3 --size 32x32 --photons 20000 --paused");
    ASSERT_EQ(create.status, 0) << create.output;
    const std::string session = capture(create, "session (\\S+) created");
    const CommandResult probe = remote("probes add " + session + " --sphere 0,0.5,0,0.2");
    ASSERT_EQ(probe.status, 0) << probe.output;
    const std::string probeId = capture(probe, "probe (\\d+) added");
    const CommandResult volume = remote("volumes add " + session + " --res 32");
    ASSERT_EQ(volume.status, 0) << volume.output;
    const std::string volumeId = capture(volume, "volume (\\d+) added");
    ASSERT_EQ(remote("sessions resume " + session).status, 0);

    const fs::path frames = dir_ / "frames";
    fs::remove_all(frames);
    const CommandResult watch = remote("watch " + session + " --until-iteration 3 --frames " +
                                       frames.string() + " --probes --paths");
    ASSERT_EQ(watch.status, 0) << watch.output;
    EXPECT_NE(watch.output.find("iteration 3"), std::string::npos) << watch.output;
    EXPECT_NE(watch.output.find("photons/s"), std::string::npos) << watch.output;
    int pngs = 0;
    for (const auto& entry : fs::directory_iterator(frames)) {
        const std::string name = entry.path().filename().string();
        if (name.rfind("frame-", 0) != 0 || entry.path().extension() != ".png") {
            continue;
        }
        ++pngs;
        const std::string png = readText(entry.path());
        ASSERT_GE(png.size(), 24u) << name;
        EXPECT_EQ(png.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8)) << name;
        EXPECT_EQ(png.substr(12, 4), "IHDR") << name;
        EXPECT_EQ(bigEndian32(png, 16), 32u) << name << " width";
        EXPECT_EQ(bigEndian32(png, 20), 32u) << name << " height";
    }
    EXPECT_GE(pngs, 1);
    const auto probeJson = nlohmann::json::parse(readText(frames / ("probe-" + probeId + ".json")));
    EXPECT_EQ(probeJson["iteration"], "3") << "ProtoJSON writes 64-bit integers as strings";
    EXPECT_EQ(probeJson["units"]["illuminance_lux"], "lx");
    EXPECT_TRUE(fs::exists(frames / ("paths-" + probeId + ".json")));

    const CommandResult paths = remote("probes paths " + session + " " + probeId);
    ASSERT_EQ(paths.status, 0) << paths.output;
    const std::regex line(R"(\n\s*([0-9.]+) %\s+\S+ W per pass\s+\S)");
    int shares = 0;
    for (auto it = std::sregex_iterator(paths.output.begin(), paths.output.end(), line);
         it != std::sregex_iterator(); ++it) {
        const double share = std::stod((*it)[1]);
        EXPECT_GT(share, 0.0);
        EXPECT_LE(share, 100.0);
        ++shares;
    }
    EXPECT_GE(shares, 1) << paths.output;

    const std::string prefix = (dir_ / "probe").string();
    const CommandResult exported =
        remote("probes export " + session + " " + probeId + " -o " + prefix);
    ASSERT_EQ(exported.status, 0) << exported.output;
    EXPECT_EQ(fs::file_size(prefix + ".raw"), 6u * 32 * 32 * 3 * 4) << "float32 RGB per texel";
    const auto sidecar = nlohmann::json::parse(readText(prefix + ".json"));
    EXPECT_EQ(sidecar["units"]["radiance"], "W/(m^2 sr)");
    EXPECT_GT(sidecar["photons_emitted"].get<uint64_t>(), 0u);

    const std::string grid = (dir_ / "volume").string();
    const CommandResult volumeExport =
        remote("volumes export " + session + " " + volumeId + " -o " + grid);
    ASSERT_EQ(volumeExport.status, 0) << volumeExport.output;
    EXPECT_EQ(fs::file_size(grid + ".raw"), 32u * 32 * 32 * 3 * 4);
    EXPECT_EQ(nlohmann::json::parse(readText(grid + ".json"))["dims"][0], 32);

    const CommandResult closed = remote("sessions close " + session);
    EXPECT_EQ(closed.status, 0) << closed.output;
    EXPECT_NE(closed.output.find("closed"), std::string::npos) << closed.output;
}

TEST_F(RemoteCli, EnumOptionsTakeAndPrintTheApiWords) {
    const std::string scene = uploadDemo();
    const CommandResult show = remote("scenes show " + scene);
    EXPECT_NE(show.output.find("emissive, "), std::string::npos) << show.output;
    const CommandResult create = remote("sessions create " + scene +
                                        " --size 16x16 --photons 2000 --paused --select caustic");
    ASSERT_EQ(create.status, 0) << create.output;
    const std::string session = capture(create, "session (\\S+) created");

    const std::string disc = "probes add " + session + " --disc 0,0.5,0,0,1,0,0.2";
    const CommandResult back = remote(disc + ",back --select direct");
    ASSERT_EQ(back.status, 0) << back.output;
    const std::string probe = capture(back, "probe (\\d+) added");
    const CommandResult sideways = remote(disc + ",sideways");
    EXPECT_EQ(sideways.status, 1);
    EXPECT_NE(sideways.output.find("--disc side: 'sideways' is not one of front, back, both"),
              std::string::npos)
        << sideways.output;
    const CommandResult gif = remote("watch " + session + " --frames " + (dir_ / "gif").string() +
                                     " --encoding gif --count 1");
    EXPECT_NE(gif.status, 0);
    EXPECT_NE(gif.output.find("png"), std::string::npos) << "the choices are listed";

    const CommandResult listed = remote("sessions show " + session);
    ASSERT_EQ(listed.status, 0) << listed.output;
    EXPECT_NE(listed.output.find("paused"), std::string::npos) << listed.output;
    EXPECT_NE(listed.output.find("caustic"), std::string::npos) << listed.output;
    EXPECT_NE(listed.output.find("probe " + probe), std::string::npos) << listed.output;
    EXPECT_EQ(remote("probes paths " + session + " " + probe + " --by object").status, 0);
    EXPECT_EQ(remote("sessions close " + session).status, 0);
}

TEST_F(RemoteCli, UnknownSessionFailsWithNotFound) {
    for (const std::string command :
         {"sessions show nope", "watch nope --seconds 5", "probes paths nope 1"}) {
        const CommandResult run = remote(command);
        EXPECT_EQ(run.status, 1) << command;
        EXPECT_NE(run.output.find("error: NOT_FOUND: session 'nope' not found"), std::string::npos)
            << command << ":\n"
            << run.output;
    }
}

TEST(RemoteCliAuth, TokenFileServerRejectsCallsWithoutTheToken) {
    ::unsetenv("LIGHTSCOPE_TOKEN");
    const fs::path tokens = test::tempDir() / "tokens.txt";
    {
        std::ofstream out(tokens);
        out << "# test tokens\ns3cret-token\n";
    }
    const ServerProcess server({"--token-file", tokens.string()});
    const std::string at = " --server " + server.address();
    const CommandResult missing = test::lightscope("scenes" + at);
    EXPECT_EQ(missing.status, 1);
    EXPECT_NE(missing.output.find("error: UNAUTHENTICATED"), std::string::npos) << missing.output;
    const CommandResult wrong = test::lightscope("scenes --token nope" + at);
    EXPECT_EQ(wrong.status, 1);
    EXPECT_NE(wrong.output.find("UNAUTHENTICATED"), std::string::npos) << wrong.output;
    const CommandResult right = test::lightscope("scenes --token s3cret-token" + at);
    EXPECT_EQ(right.status, 0) << right.output;
    const CommandResult file =
        test::lightscope("sessions list --token-file " + tokens.string() + at);
    EXPECT_EQ(file.status, 0) << file.output;
}

} // namespace
} // namespace ls
