// The scene store's file I/O, every call checked: creating and writing upload files, writing a
// whole file, and fsync of files and folders so that a rename that publishes them survives a
// crash or power loss with complete contents. Failures throw storageError (a full disk is
// RESOURCE_EXHAUSTED); `action` completes "the server could not ...".
#pragma once

#include <cstdint>
#include <filesystem>
#include <string_view>

namespace ls::server {

// Creates (or truncates) a file of `size` zero bytes.
void createFile(const std::filesystem::path& path, uint64_t size, std::string_view action);
// Writes `data` at `offset` of an existing file.
void writeAt(const std::filesystem::path& path, uint64_t offset, std::string_view data,
             std::string_view action);
// Writes a whole new file (not synced: syncTree does that before the file is published).
void writeFile(const std::filesystem::path& path, std::string_view data, std::string_view action);
// Fsyncs every file and folder under `root`, and `root` itself.
void syncTree(const std::filesystem::path& root, std::string_view action);
// Fsyncs one file or folder (after a rename into it, the folder holding the new name).
void syncPath(const std::filesystem::path& path, std::string_view action);

} // namespace ls::server
