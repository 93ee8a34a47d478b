// The built web page on the HTTP port: GET and HEAD of the files under a web root (Vite's
// dist/), with content types, `index.html` for folders and for unknown paths without an
// extension (the page routes in the browser), and caching by name: files under /assets/ carry
// content hashes in their names, so they are immutable for a year; everything else is
// revalidated (no-cache). Text, scripts and JSON go out gzip-encoded to clients that accept it,
// compressed once (static_file_cache.h). Paths that leave the root are refused.
#pragma once

#include <filesystem>
#include <httplib.h>

namespace ls::server {

// Routes GET (and so HEAD) of every path not routed before on `server` to files under `root`.
void serveStaticFiles(httplib::Server& server, std::filesystem::path root);

// The Content-Type for a file name, by extension ("application/octet-stream" if unknown).
const char* contentTypeOf(const std::filesystem::path& file);

} // namespace ls::server
