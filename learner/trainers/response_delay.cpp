#include "learner/trainers/response_delay.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

namespace clicker::learner::trainers {

ResponseDelay ResponseDelay::gamma(double shape, double scale, double clip_low, double clip_high)
{
    if (!(shape > 0.0) || !(scale > 0.0) || !std::isfinite(shape) || !std::isfinite(scale)) {
        throw std::invalid_argument("gamma response delay needs positive shape and scale");
    }
    if (!(clip_low >= 0.0) || !(clip_high >= clip_low) || !std::isfinite(clip_high)) {
        throw std::invalid_argument("gamma response delay needs 0 <= clip_low <= clip_high");
    }
    return ResponseDelay(Kind::gamma, shape, scale, clip_low, clip_high);
}

ResponseDelay ResponseDelay::uniform(double low, double high)
{
    if (!(low >= 0.0) || !(high >= low) || !std::isfinite(high)) {
        throw std::invalid_argument("uniform response delay needs 0 <= low <= high");
    }
    return ResponseDelay(Kind::uniform, 0.0, 0.0, low, high);
}

double ResponseDelay::sample(Rng& rng) const
{
    if (kind_ == Kind::gamma) {
        std::gamma_distribution<double> g(a_, b_);
        return std::clamp(g(rng), low_, high_);
    }
    if (low_ == high_) {
        return low_;
    }
    std::uniform_real_distribution<double> u(low_, high_);
    return u(rng);
}

} // namespace clicker::learner::trainers
