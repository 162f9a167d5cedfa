#include "scene/gltf_files.hpp"

#include <fstream>
#include <system_error>
#include <vector>

namespace huygens::detail {
namespace fs = std::filesystem;

namespace {

bool inside(const fs::path& path, const fs::path& folder) {
    const fs::path relative = path.lexically_relative(folder);
    return !relative.empty() && *relative.begin() != "..";
}

std::string mebibytes(std::uintmax_t bytes) { return std::to_string((bytes + (1u << 20) - 1) >> 20) + " MiB"; }

bool readConfined(std::vector<unsigned char>* out, std::string* err, const std::string& joined, void* user) {
    ExternalFiles& files = *static_cast<ExternalFiles*>(user);
    // tinygltf joins the folder and the (percent-decoded) URI; the URI is what the file says.
    const fs::path path(joined);
    const std::size_t prefix = files.joinedFolder.empty() ? 0 : files.joinedFolder.size() + 1;
    const std::string uri = "uri '" + excerpt(joined.size() >= prefix ? joined.substr(prefix) : joined) + "'";
    auto refuse = [&](const std::string& problem) {
        if (files.refusal.empty()) files.refusal = uri + " " + problem;
        if (err) *err = files.refusal;
        return false;
    };
    std::error_code error;
    const fs::path resolved = fs::weakly_canonical(fs::absolute(path, error), error);
    if (error) return refuse("cannot be resolved (" + error.message() + ")");
    if (!files.allowOutsideFolder && !inside(resolved, files.folder))
        return refuse("points outside the scene's folder (to " + excerpt(resolved.string()) +
                      "); --allow-external-files allows it");
    const fs::file_status status = fs::status(resolved, error);
    if (!fs::exists(status)) {
        files.missing = uri + " names no file";
        if (err) *err = files.missing;
        return false;
    }
    if (fs::is_directory(status)) return refuse("names a directory, not a file");
    if (!fs::is_regular_file(status)) return refuse("names a device, FIFO or socket, not a file");
    const std::uintmax_t size = fs::file_size(resolved, error);
    if (error) return refuse("cannot be read (" + error.message() + ")");
    if (size > files.bytesLeft)
        return refuse("is " + mebibytes(size) + "; the scene's files may take " + mebibytes(files.bytesLeft) +
                      " more of memory");
    std::ifstream in(resolved, std::ios::binary);
    out->resize(std::size_t(size));
    if (!in || !in.read(reinterpret_cast<char*>(out->data()), std::streamsize(size))) return refuse("cannot be read");
    files.bytesLeft -= size;
    return true;
}

}  // namespace

ExternalFiles externalFilesOf(const fs::path& sceneFolder, bool allowOutsideFolder, std::uintmax_t byteBudget) {
    ExternalFiles files;
    files.joinedFolder = sceneFolder.string();
    std::error_code error;
    files.folder = fs::weakly_canonical(fs::absolute(sceneFolder.empty() ? fs::path(".") : sceneFolder), error);
    files.allowOutsideFolder = allowOutsideFolder;
    files.bytesLeft = byteBudget;
    return files;
}

tinygltf::FsCallbacks confinedFileSystem(ExternalFiles& files) {
    tinygltf::FsCallbacks callbacks{};
    // Every joined path "exists": readConfined says why one cannot be read, in our words.
    callbacks.FileExists = [](const std::string& path, void*) { return !path.empty(); };
    callbacks.ExpandFilePath = [](const std::string& path, void*) { return path; };
    callbacks.ReadWholeFile = &readConfined;
    callbacks.WriteWholeFile = [](std::string* err, const std::string&, const std::vector<unsigned char>&, void*) {
        if (err) *err = "scene loading writes no files";
        return false;
    };
    callbacks.user_data = &files;
    return callbacks;
}

std::string excerpt(const std::string& text, std::size_t limit) {
    std::string line;
    for (char c : text) {
        if (line.size() >= limit) return line + "...";
        line += (c == '\n' || c == '\r' || c == '\t') ? ' ' : c;
    }
    return line;
}

}  // namespace huygens::detail
