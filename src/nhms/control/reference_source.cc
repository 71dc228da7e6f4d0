#include "nhms/control/reference_source.h"

#include <cmath>
#include <utility>

namespace nhms {

ReferenceSource::ReferenceSource(std::unique_ptr<Scenario> scenario, double period_s,
                                 double bessel_cutoff_rad_s)
    : scenario_(std::move(scenario)),
      setpoints_(dynamic_cast<SetpointScenario*>(scenario_.get())),
      trajectory_(bessel_cutoff_rad_s, period_s) {}

void ReferenceSource::Advance(double t_k) {
  trajectory_.Step(scenario_->RawReference(std::round(t_k * 1e6) * 1e-6));
}

}  // namespace nhms
