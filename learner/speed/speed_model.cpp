#include "learner/speed/speed_model.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace clicker::learner::speed {

std::string_view speed_kind_name(SpeedKind k)
{
    switch (k) {
    case SpeedKind::fixed: return "fixed";
    case SpeedKind::linear: return "linear";
    case SpeedKind::sigmoid: return "sigmoid";
    case SpeedKind::threshold: return "threshold";
    }
    throw std::invalid_argument("unknown speed kind");
}

void SpeedModel::validate() const
{
    const SpeedModel& m = *this;
    const auto finite = [](double x) { return std::isfinite(x); };
    if (!finite(m.theta_fast) || !finite(m.theta_slow) || m.theta_fast <= 0.0 || m.theta_slow < m.theta_fast) {
        throw std::invalid_argument("speed model: need 0 < theta_fast <= theta_slow, got " +
                                    std::to_string(m.theta_fast) + " and " + std::to_string(m.theta_slow));
    }
    if (!finite(m.fixed_interval) || m.fixed_interval <= 0.0) {
        throw std::invalid_argument("speed model: fixed_interval must be > 0");
    }
    if (!finite(m.sigmoid_slope) || m.sigmoid_slope <= 0.0) {
        throw std::invalid_argument("speed model: sigmoid_slope must be > 0");
    }
    // A natural entropy reaches ln |A(s)|; 3 (ln 20) bounds every domain here.
    const double h_max = m.entropy == EntropyBase::natural ? 3.0 : 1.0;
    if (!(m.sigmoid_centre >= 0.0 && m.sigmoid_centre <= h_max)) {
        throw std::invalid_argument("speed model: sigmoid_centre is an entropy and must lie in [0, 1] (natural: [0, 3])");
    }
    if (!(m.threshold >= 0.0 && m.threshold <= h_max)) {
        throw std::invalid_argument("speed model: threshold is an entropy and must lie in [0, 1] (natural: [0, 3])");
    }
}

double SpeedModel::interval_seconds(double h) const
{
    validate();
    const SpeedModel& m = *this;
    // 1e-12 of slack: a normalised entropy computed in floating point can
    // land a hair above 1 for a uniform distribution.
    if (!(h >= -1e-12 && std::isfinite(h)) || (m.entropy == EntropyBase::normalised && h > 1.0 + 1e-12)) {
        throw std::invalid_argument("speed model: entropy must lie in [0, 1] (normalised) or be >= 0 (natural), got " +
                                    std::to_string(h));
    }
    const double tf = m.theta_fast;
    const double ts = m.theta_slow;
    switch (m.kind) {
    case SpeedKind::fixed: return m.fixed_interval;
    case SpeedKind::linear: return std::min(ts, tf + (ts - tf) * h);
    case SpeedKind::sigmoid: return tf + (ts - tf) / (1.0 + std::exp(-m.sigmoid_slope * (h - m.sigmoid_centre)));
    case SpeedKind::threshold: return h > m.threshold ? ts : tf;
    }
    throw std::invalid_argument("speed model: unknown kind");
}

} // namespace clicker::learner::speed
