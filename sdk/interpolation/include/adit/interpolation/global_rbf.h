// The global radial-basis methods: one RbfModel fitted through every data
// point, answering in world coordinates as an Interpolant. Reports `stage`
// ("solving the spline system") and honours cancellation before the solve.
#pragma once

#include <adit/interpolation/rbf_model.h>
#include <adit/interpolation/scattered_data.h>

#include <adit/interpolator.h>
#include <adit/progress.h>

#include <memory>
#include <string>

namespace adit::interpolation {

// shape and what as for RbfModel::fit.
std::unique_ptr<Interpolant> fit_global_rbf(RbfKernel kernel, double shape,
                                            const ScatteredData& data, const std::string& what,
                                            const std::string& stage, Progress& progress);

}  // namespace adit::interpolation
