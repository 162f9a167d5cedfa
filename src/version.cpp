#include <string>

#include "huygens/engine.hpp"

namespace huygens {
std::string versionString() { return std::string("huygens ") + HUYGENS_VERSION; }
}  // namespace huygens
