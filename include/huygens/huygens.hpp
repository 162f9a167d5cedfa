// Everything a host application needs: #include <huygens/huygens.hpp>.
#pragma once
#include "huygens/engine.hpp"
#include "huygens/error.hpp"
#include "huygens/image.hpp"
#include "huygens/metrics.hpp"
#include "huygens/renderer.hpp"
#include "huygens/scene.hpp"
