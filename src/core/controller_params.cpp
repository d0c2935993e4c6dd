#include "core/controller_params.hpp"

#include <cmath>
#include <sstream>

#include "core/units.hpp"

namespace scarab {

std::string validate(const ControllerParams& p) {
  if (!(p.pfn.pc2_threshold < p.pfn.pc1_threshold)) {
    return "pfn.pc2_threshold: must be below pfn.pc1_threshold (PC2's wider window, which "
           "times the BC swing, must overlap PC1's, which times the lift)";
  }
  if (cpg_period_steps(p.cpg) <= 0.0) {
    return "cpg: these weights do not oscillate (self_weight too small for the cross weights)";
  }
  // A threshold o0 never crosses leaves its ramp at one end: PC1 above
  // the cycle's highest o0 never lifts a leg, PC2 below its lowest never
  // lets it go.
  const CpgOutputRange o0 = cpg_output_range(p.cpg);
  if (!(o0.min < p.pfn.pc2_threshold && p.pfn.pc1_threshold < o0.max)) {
    std::ostringstream msg;
    msg << "pfn: pc2_threshold " << p.pfn.pc2_threshold << " and pc1_threshold " << p.pfn.pc1_threshold
        << " must lie within the CPG's output o0, which spans [" << o0.min << ", " << o0.max
        << "] with these cpg values (else the PFN never switches)";
    return msg.str();
  }
  const double offset = tripod_phase_offset_rad(p.cpg, p.tripod_delay_steps);
  if (std::abs(offset - kPi) > kTripodPhaseToleranceRad) {
    std::ostringstream msg;
    msg << "tripod_delay_steps: " << p.tripod_delay_steps << " steps at cpg.startup_modulatory_input "
        << p.cpg.startup_modulatory_input << " leave the tripods " << offset
        << " rad apart (allowed: pi +- " << kTripodPhaseToleranceRad << ")";
    return msg.str();
  }
  return {};
}

}  // namespace scarab
