// The learned stance classifier's log-odds (stance_model.hpp).
#include "footnav/core/detectors/stance_model.hpp"

namespace footnav::core {

real stance_logit(const StanceModel& model, const real x[kStanceFeatures]) {
  real z = model.bias;
  for (int i = 0; i < kStanceFeatures; ++i) z += model.weights[i] * x[i];
  return z;
}

}  // namespace footnav::core
