// Internal: writing an output file under a temporary name beside the target and
// renaming it into place, so that readers never see a half-written file and a failed
// write leaves nothing behind. Shared by the EXR and PNG writers.
#pragma once
#include <atomic>
#include <cerrno>
#include <exception>
#include <filesystem>
#include <string>
#include <system_error>
#include <utility>

#include <signal.h>
#include <unistd.h>

#include "huygens/error.hpp"

namespace huygens::detail {

// Library messages must be one line; third-party exceptions sometimes are not.
inline std::string oneLine(std::string text) {
    for (char& c : text)
        if (c == '\n' || c == '\r') c = ' ';
    while (!text.empty() && text.back() == ' ') text.pop_back();
    return text;
}

[[noreturn]] inline void throwOutputError(const std::filesystem::path& path, const std::string& reason) {
    throw OutputError(oneLine(path.string() + ": " + reason));
}

// The directory a file named `path` would be created in.
inline std::filesystem::path parentDirectoryOf(const std::filesystem::path& path) {
    const std::filesystem::path parent = path.parent_path();
    return parent.empty() ? std::filesystem::path(".") : parent;
}

// Checks up front what would otherwise surface as an obscure error deep inside a
// writer library: the directory must exist and be writable.
inline void checkOutputDirectory(const std::filesystem::path& path) {
    namespace fs = std::filesystem;
    if (path.empty()) throw OutputError("output path is empty");
    if (!path.has_filename()) throwOutputError(path, "path names a directory, not a file");
    const fs::path directory = parentDirectoryOf(path);
    std::error_code ec;
    const fs::file_status status = fs::status(directory, ec);
    if (!fs::exists(status)) throwOutputError(path, "directory '" + directory.string() + "' does not exist");
    if (!fs::is_directory(status)) throwOutputError(path, "'" + directory.string() + "' is not a directory");
    if (::access(directory.c_str(), W_OK | X_OK) != 0)
        throwOutputError(path, "permission denied: cannot create files in directory '" + directory.string() + "'");
}

// "<dir>/<name>.tmp-<pid>-<n>": unique per process and call, in the target's directory
// so that the final rename stays on one file system and is atomic.
inline std::filesystem::path temporaryPathFor(const std::filesystem::path& path) {
    static std::atomic<unsigned> counter{0};
    std::filesystem::path temporary = path;
    temporary += ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(counter++);
    return temporary;
}

// Removes "<name>.tmp-<pid>-<n>" files beside `path` whose process is gone: what a
// writer killed by SIGKILL (or a crash) left; a live process's temporaries stay.
inline void removeStaleTemporaries(const std::filesystem::path& path) {
    namespace fs = std::filesystem;
    const std::string prefix = path.filename().string() + ".tmp-";
    std::error_code ec;
    for (fs::directory_iterator it(parentDirectoryOf(path), ec), end; !ec && it != end; it.increment(ec)) {
        const std::string name = it->path().filename().string();
        if (name.rfind(prefix, 0) != 0) continue;
        const std::string rest = name.substr(prefix.size());  // "<pid>-<n>"
        const std::size_t dash = rest.find('-');
        const auto digits = [](const std::string& text) {
            return !text.empty() && text.size() <= 10 && text.find_first_not_of("0123456789") == std::string::npos;
        };
        if (dash == std::string::npos || !digits(rest.substr(0, dash)) || !digits(rest.substr(dash + 1))) continue;
        const long pid = std::stol(rest.substr(0, dash));
        if (pid <= 0 || pid == long(::getpid())) continue;
        if (::kill(pid_t(pid), 0) == 0 || errno != ESRCH) continue;  // alive, or not ours to judge
        std::error_code ignored;
        fs::remove(it->path(), ignored);
    }
}

// Calls writeTo(temporaryPath), then renames the temporary file onto `path` (replacing
// an existing file atomically). Whatever writeTo throws, and a failed rename, become an
// OutputError "<path>: <reason>", and the temporary file is removed.
template <class WriteFunction>
void writeAtomically(const std::filesystem::path& path, WriteFunction&& writeTo) {
    checkOutputDirectory(path);
    removeStaleTemporaries(path);
    const std::filesystem::path temporary = temporaryPathFor(path);
    auto removeTemporary = [&] {
        std::error_code ignored;
        std::filesystem::remove(temporary, ignored);
    };
    try {
        std::forward<WriteFunction>(writeTo)(temporary);
    } catch (const std::exception& e) {
        removeTemporary();
        throwOutputError(path, e.what());
    } catch (...) {
        removeTemporary();
        throwOutputError(path, "unknown error while writing");
    }
    std::error_code ec;
    std::filesystem::rename(temporary, path, ec);
    if (ec) {
        removeTemporary();
        throwOutputError(path, "cannot move the finished file into place: " + ec.message());
    }
}

}  // namespace huygens::detail
