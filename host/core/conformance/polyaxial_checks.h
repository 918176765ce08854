// The failure-criterion battery's checks of the sigma2 form
// (PolyaxialEnvelope): the margin is defined, agrees with sigma1_at_failure
// in triaxial compression, crosses once along the host's paths, and both
// strength factor methods give SF = 1 on the envelope at every Lode
// parameter (docs/strength-factor.md, "Conformance").
#pragma once

#include "core/conformance/report.h"

#include <adit/failure_criterion.h>

namespace adit::core::conformance {

// scale: the envelope's unconfined strength sigma1f(0), > 0; the checks
// sample sigma3 from -scale to 3 scale.
void check_polyaxial_envelope(const PolyaxialEnvelope& envelope, double scale, Report& report);

}  // namespace adit::core::conformance
