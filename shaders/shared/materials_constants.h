// Named metals and their tabulated optical constants, shared by C++ and GLSL
// (shaders/lib/metals.glsl interpolates them; docs/physics/optics.md cites the sources).
//
// One concatenated table: metal m owns rows kMetalTableFirst[m] ..
// kMetalTableFirst[m] + kMetalTableRows[m] − 1, sorted by increasing vacuum wavelength.
// Complex index n + iκ (κ > 0 absorbs, fields ∝ exp(i(kz − ωt))).
//   Au, Ag: Johnson & Christy, Phys. Rev. B 6, 4370 (1972), Table I, at their photon
//           energies 3.37 … 1.64 eV (λ = 1239.84 nm·eV / E).
//   Cu:     the copper data pbrt-v3 and Mitsuba 0.6 ship (luxpop.com, attributed to Palik,
//           Handbook of Optical Constants of Solids, 1985), 0.1 eV steps 3.4 … 1.6 eV, with
//           the 3.3 and 3.1 eV rows replaced by Palik's interpolated (docs/physics/optics.md).
//   Al:     Rakić et al., Appl. Opt. 37, 5271 (1998), Lorentz–Drude model for Al
//           evaluated every 20 nm (parameters in docs/physics/optics.md).
#ifndef HUYGENS_MATERIALS_CONSTANTS_H
#define HUYGENS_MATERIALS_CONSTANTS_H
#include "host_device.h"

HD_BEGIN_NAMESPACE

HD_CONST(uint, kMetalGold, 0u);
HD_CONST(uint, kMetalSilver, 1u);
HD_CONST(uint, kMetalCopper, 2u);
HD_CONST(uint, kMetalAluminium, 3u);
HD_CONST(uint, kMetalCount, 4u);

HD_CONST(uint, kMetalTableSize, 70u);     // rows of all metals
HD_CONST(uint, kMetalTableMaxRows, 21u);  // rows of the longest metal (bounds the search)

HD_END_NAMESPACE

// The data as initializer lists, so C++ and GLSL compile the very same numbers.
#define HUYGENS_METAL_TABLE_FIRST 0u, 15u, 30u, 49u
#define HUYGENS_METAL_TABLE_ROWS 15u, 15u, 19u, 21u

#define HUYGENS_METAL_TABLE_LAMBDA_NM                                                          \
    /* Au */ 367.9, 381.5, 397.4, 413.3, 430.5, 450.9, 471.4, 495.9, 520.9, 548.6, 582.1, 616.8, \
    659.5, 704.5, 756.0,                                                                         \
    /* Ag */ 367.9, 381.5, 397.4, 413.3, 430.5, 450.9, 471.4, 495.9, 520.9, 548.6, 582.1, 616.8, \
    659.5, 704.5, 756.0,                                                                         \
    /* Cu */ 364.7, 375.7, 387.5, 399.9, 413.3, 427.5, 442.8, 459.2, 476.9, 495.9, 516.6, 539.1, \
    563.6, 590.4, 619.9, 652.5, 688.8, 729.3, 774.9,                                             \
    /* Al */ 360.0, 380.0, 400.0, 420.0, 440.0, 460.0, 480.0, 500.0, 520.0, 540.0, 560.0, 580.0, \
    600.0, 620.0, 640.0, 660.0, 680.0, 700.0, 720.0, 740.0, 760.0

#define HUYGENS_METAL_TABLE_N                                                                  \
    /* Au */ 1.48, 1.46, 1.47, 1.46, 1.45, 1.38, 1.31, 1.04, 0.62, 0.43, 0.29, 0.21, 0.14, 0.13,  \
    0.14,                                                                                        \
    /* Ag */ 0.07, 0.05, 0.05, 0.05, 0.04, 0.04, 0.05, 0.05, 0.05, 0.06, 0.05, 0.06, 0.05, 0.04,  \
    0.03,                                                                                        \
    /* Cu */ 1.27, 1.221, 1.18, 1.180, 1.18, 1.175, 1.17, 1.16, 1.15, 1.135, 1.12, 1.04, 0.826,    \
    0.468, 0.272, 0.214, 0.213, 0.223, 0.25,                                                     \
    /* Al */ 0.3643, 0.4070, 0.4534, 0.5040, 0.5598, 0.6211, 0.6882, 0.7612, 0.8395, 0.9226,      \
    1.0094, 1.0987, 1.1893, 1.2807, 1.3731, 1.4690, 1.5730, 1.6935, 1.8421, 2.0304, 2.2595

#define HUYGENS_METAL_TABLE_K                                                                  \
    /* Au */ 1.895, 1.933, 1.952, 1.958, 1.948, 1.914, 1.849, 1.833, 2.081, 2.455, 2.863, 3.272,  \
    3.697, 4.103, 4.542,                                                                         \
    /* Ag */ 1.657, 1.864, 2.070, 2.275, 2.462, 2.657, 2.869, 3.093, 3.324, 3.586, 3.858, 4.152,  \
    4.483, 4.838, 5.242,                                                                         \
    /* Cu */ 1.95, 2.081, 2.21, 2.210, 2.21, 2.289, 2.362, 2.433, 2.504, 2.564, 2.605, 2.583, 2.599, \
    2.809, 3.24, 3.67, 4.05, 4.43, 4.817,                                                        \
    /* Al */ 4.2191, 4.4628, 4.7062, 4.9489, 5.1906, 5.4303, 5.6671, 5.8999, 6.1277, 6.3496,      \
    6.5649, 6.7736, 6.9763, 7.1743, 7.3698, 7.5652, 7.7623, 7.9604, 8.1528, 8.3217, 8.4327

#ifdef __cplusplus
namespace huygens::gpu {
inline constexpr uint kMetalTableFirst[kMetalCount] = {HUYGENS_METAL_TABLE_FIRST};
inline constexpr uint kMetalTableRows[kMetalCount] = {HUYGENS_METAL_TABLE_ROWS};
inline constexpr float kMetalTableLambda_nm[kMetalTableSize] = {HUYGENS_METAL_TABLE_LAMBDA_NM};
inline constexpr float kMetalTableN[kMetalTableSize] = {HUYGENS_METAL_TABLE_N};
inline constexpr float kMetalTableK[kMetalTableSize] = {HUYGENS_METAL_TABLE_K};
}  // namespace huygens::gpu
#else
const uint kMetalTableFirst[kMetalCount] = uint[kMetalCount](HUYGENS_METAL_TABLE_FIRST);
const uint kMetalTableRows[kMetalCount] = uint[kMetalCount](HUYGENS_METAL_TABLE_ROWS);
const float kMetalTableLambda_nm[kMetalTableSize] = float[kMetalTableSize](HUYGENS_METAL_TABLE_LAMBDA_NM);
const float kMetalTableN[kMetalTableSize] = float[kMetalTableSize](HUYGENS_METAL_TABLE_N);
const float kMetalTableK[kMetalTableSize] = float[kMetalTableSize](HUYGENS_METAL_TABLE_K);
#endif

#endif
