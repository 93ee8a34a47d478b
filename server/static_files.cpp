// Static files of the web page; see static_files.h.
#include "server/static_files.h"

#include "server/static_file_cache.h"

#include <array>
#include <cstdlib>
#include <memory>
#include <string_view>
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

// Types worth compressing: text, scripts, JSON, SVG, WebAssembly and glTF JSON.
bool compressible(std::string_view type) {
    return type.starts_with("text/") || type.starts_with("application/json") ||
           type == "image/svg+xml" || type == "application/wasm" || type == "model/gltf+json" ||
           type == "application/manifest+json";
}

std::string_view trimmed(std::string_view text) {
    const size_t first = text.find_first_not_of(' ');
    return first == std::string_view::npos
               ? std::string_view()
               : text.substr(first, text.find_last_not_of(' ') - first + 1);
}

// Whether the request accepts gzip (a "gzip" coding in Accept-Encoding with no q=0) and asks for
// no byte range (ranges name bytes of the file as it is).
bool wantsGzip(const httplib::Request& request) {
    if (request.has_header("Range")) {
        return false;
    }
    const std::string accept = request.get_header_value("Accept-Encoding");
    for (size_t start = 0; start <= accept.size();) {
        const size_t end = std::min(accept.find(',', start), accept.size());
        const std::string_view coding(accept.data() + start, end - start);
        start = end + 1;
        const size_t semicolon = std::min(coding.find(';'), coding.size());
        if (trimmed(coding.substr(0, semicolon)) != "gzip") {
            continue;
        }
        const std::string_view parameter =
            trimmed(coding.substr(std::min(semicolon + 1, coding.size())));
        return !parameter.starts_with("q=") ||
               std::strtod(std::string(parameter.substr(2)).c_str(), nullptr) > 0;
    }
    return false;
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
    auto cache = std::make_shared<StaticFileCache>();
    const auto handler = [root = std::move(root), cache](const httplib::Request& request,
                                                         httplib::Response& response) {
        const std::filesystem::path file = resolve(root, request.path);
        if (file.empty()) {
            response.status = 404;
            response.set_content("not found\n", "text/plain");
            return;
        }
        const char* type = contentTypeOf(file);
        const bool compresses = compressible(type);
        const std::shared_ptr<const StaticFile> content = cache->get(file, compresses);
        const bool hashed = request.path.starts_with("/assets/");
        response.set_header("Cache-Control",
                            hashed ? "public, max-age=31536000, immutable" : "no-cache");
        response.set_header("X-Content-Type-Options", "nosniff");
        if (compresses) {
            response.set_header("Vary", "Accept-Encoding");
        }
        const bool gzip = !content->gzip.empty() && wantsGzip(request);
        if (gzip) {
            response.set_header("Content-Encoding", "gzip");
        }
        // Sent through a sized content provider, which httplib never compresses again.
        response.set_content_provider(
            (gzip ? content->gzip : content->bytes).size(), type,
            [content, gzip](size_t offset, size_t length, httplib::DataSink& sink) {
                return sink.write((gzip ? content->gzip : content->bytes).data() + offset, length);
            });
    };
    server.Get(R"(/.*)", handler);
}

} // namespace ls::server
