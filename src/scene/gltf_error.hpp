// Internal: the one-line error every glTF loading step throws, "<what>: <problem>"
// (sceneFromModel adds the file name).
#pragma once
#include <string>

#include "huygens/error.hpp"

namespace huygens::detail {

[[noreturn]] inline void fail(const std::string& what, const std::string& problem) {
    throw InputError(what + ": " + problem);
}

}  // namespace huygens::detail
