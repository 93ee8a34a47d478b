// Static files of the web page; see static_files.h.
#include "server/static_files.h"

#include <array>
#include <fstream>
#include <sstream>
#include <utility>

namespace ls::server {

namespace {

constexpr std::array<std::pair<const char*, const char*>, 16> kTypes = {{
    {".html", "text/html; charset=utf-8"},
    {".js", "text/javascript; charset=utf-8"},
    {".mjs", "text/javascript; charset=utf-8"},
    {".css", "text/css; charset=utf-8"},
    {".json", "application/json"},
    {".map", "application/json"},
    {".svg", "image/svg+xml"},
    {".png", "image/png"},
    {".jpg", "image/jpeg"},
    {".ico", "image/x-icon"},
    {".wasm", "application/wasm"},
    {".woff2", "font/woff2"},
    {".glb", "model/gltf-binary"},
    {".gltf", "model/gltf+json"},
    {".txt", "text/plain; charset=utf-8"},
    {".webmanifest", "application/manifest+json"},
}};

// The file a URL path names under `root`, or empty when it leaves the root or does not exist.
std::filesystem::path resolve(const std::filesystem::path& root, const std::string& urlPath) {
    const std::filesystem::path relative = std::filesystem::path(urlPath).relative_path();
    for (const auto& part : relative) {
        if (part == ".." || part == ".") {
            return {};
        }
    }
    std::filesystem::path file = root / relative;
    std::error_code error;
    if (std::filesystem::is_directory(file, error)) {
        file /= "index.html";
    } else if (!std::filesystem::exists(file, error) && !relative.has_extension()) {
        file = root / "index.html"; // a route of the page itself
    }
    return std::filesystem::is_regular_file(file, error) ? file : std::filesystem::path();
}

} // namespace

const char* contentTypeOf(const std::filesystem::path& file) {
    const std::string extension = file.extension().string();
    for (const auto& [ext, type] : kTypes) {
        if (extension == ext) {
            return type;
        }
    }
    return "application/octet-stream";
}

void serveStaticFiles(httplib::Server& server, std::filesystem::path root) {
    const auto handler = [root = std::move(root)](const httplib::Request& request,
                                                  httplib::Response& response) {
        const std::filesystem::path file = resolve(root, request.path);
        if (file.empty()) {
            response.status = 404;
            response.set_content("not found\n", "text/plain");
            return;
        }
        std::ifstream in(file, std::ios::binary);
        std::stringstream bytes;
        bytes << in.rdbuf();
        const bool hashed = request.path.starts_with("/assets/");
        response.set_header("Cache-Control",
                            hashed ? "public, max-age=31536000, immutable" : "no-cache");
        response.set_header("X-Content-Type-Options", "nosniff");
        response.set_content(bytes.str(), contentTypeOf(file));
    };
    server.Get(R"(/.*)", handler);
}

} // namespace ls::server
