// The scalar type of the portable core.
//
// Double on the host by default; the microcontroller build (no FPU, soft float) defines
// FOOTNAV_REAL_FLOAT so that every estimator runs in single precision. Timestamps stay
// double everywhere: a float holds 3600 s only to 0.24 ms, a tenth of a 400 Hz period.
#pragma once

namespace footnav::core {

#if defined(FOOTNAV_REAL_FLOAT)
using real = float;
#else
using real = double;
#endif

}  // namespace footnav::core
