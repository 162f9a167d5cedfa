// Internal: the files a glTF file's URIs may name (docs/cli.md "Input limits"). tinygltf
// reads every external buffer and image through these callbacks: regular files inside the
// scene's folder (symbolic links resolved) unless the user allows files elsewhere; never a
// directory, a device, a FIFO or a socket; and no more bytes in all than the budget.
#pragma once
#include <cstdint>
#include <filesystem>
#include <string>

#include "scene/gltf_model.hpp"

namespace huygens::detail {

struct ExternalFiles {
    std::string joinedFolder;      // the folder as tinygltf joins it to each URI ("" for the current one)
    std::filesystem::path folder;  // the same, canonical
    bool allowOutsideFolder = false;
    std::uintmax_t bytesLeft = 0;  // for every external file together
    std::string refusal;           // the first file refused: fails the load, whatever tinygltf makes of it
    std::string missing;           // the last URI that names no file: tinygltf decides (buffer: error, image: warning)
};

// `files` must outlive the load. `sceneFolder` is where tinygltf joins relative URIs.
ExternalFiles externalFilesOf(const std::filesystem::path& sceneFolder, bool allowOutsideFolder,
                              std::uintmax_t byteBudget);
tinygltf::FsCallbacks confinedFileSystem(ExternalFiles& files);

// At most `limit` characters of `text`, on one line, with "..." where it was cut: for
// quoting a value in a message without echoing a megabyte back.
std::string excerpt(const std::string& text, std::size_t limit = 60);

}  // namespace huygens::detail
