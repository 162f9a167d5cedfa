// HUYGENS_API marks the public API. The library is built with -fvisibility=hidden, so
// only what carries this mark is exported from libhuygens.so; everything else stays
// inside the library.
#pragma once

#define HUYGENS_API __attribute__((visibility("default")))
