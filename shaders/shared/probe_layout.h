// Bindings and workgroup size of the probe kernels in shaders/tests/ (optics_probe,
// coherence_probe, spectrum_probe; used by tests/ only): rows in, results out, one row
// per invocation; spectrum_probe also reads an alias table and the uplift table.
#ifndef HUYGENS_PROBE_LAYOUT_H
#define HUYGENS_PROBE_LAYOUT_H
#include "host_device.h"

HD_BEGIN_NAMESPACE

HD_CONST(uint, kProbeRowsBinding, 0u);
HD_CONST(uint, kProbeResultsBinding, 1u);
HD_CONST(uint, kProbeAliasTableBinding, 2u);
HD_CONST(uint, kProbeUpliftTableBinding, 3u);
HD_CONST(uint, kProbeWorkgroupSize, 64u);

HD_END_NAMESPACE
#endif
