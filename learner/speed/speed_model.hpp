#pragma once
// LAMBDAS speed control: the pause after an action (the trainer's feedback
// window) as a function of the agent's normalised action entropy H in
// [0, 1] (SABLAgent.getLinearSpeed / getSigmoidSpeed / getThresholdSpeed).
//
// Why the sigmoid is centred at 0.5 and not at theta_f: Eq. 4 of the
// LAMBDAS paper (shared/seeds/000_*, Peng et al. 2016) prints
// 1 / (1 + exp(-slope (H - theta_f))), but the authors' code centres it at
// 0.5, and with H normalised to [0, 1] and theta_f = 0.5 s a centre
// measured in seconds makes no sense: the printed form is a notation slip
// (learner-algorithms.md section 4). The default centre 0.5 equals theta_f
// only numerically.

#include "learner/speed/entropy.hpp"

#include <string_view>

namespace clicker::learner::speed {

enum class SpeedKind { fixed, linear, sigmoid, threshold };

[[nodiscard]] std::string_view speed_kind_name(SpeedKind k);

struct SpeedModel {
    SpeedKind kind = SpeedKind::fixed;
    double theta_fast = 0.5;      // seconds: the shortest pause (H = 0)
    double theta_slow = 2.0;      // seconds: the longest pause (H = 1)
    double sigmoid_centre = 0.5;  // in entropy units, see above
    double sigmoid_slope = 10.0;
    double threshold = 0.1;       // entropy above which the agent slows down
    double fixed_interval = 1.2;  // seconds; DynamicFeedbackEnvironment's default 1200 ms
    EntropyBase entropy = EntropyBase::normalised; // which H the agent computes (entropy.hpp)

    // Throws std::invalid_argument unless 0 < theta_fast <= theta_slow
    // (finite), fixed_interval > 0, slope > 0, centre and threshold in [0, 1].
    void validate() const;

    // The pause in seconds for entropy h (validated to be finite and >= 0;
    // a normalised h lies in [0, 1], a natural one up to ln |A(s)|):
    //   fixed:     fixed_interval
    //   linear:    tf + (ts - tf) h, at most ts ("the agent speed varies from
    //              theta_f to theta_s", which a natural h above 1 would pass)
    //   sigmoid:   tf + (ts - tf) / (1 + exp(-slope (h - centre)))
    //   threshold: ts if h > threshold else tf
    [[nodiscard]] double interval_seconds(double h) const;
};

} // namespace clicker::learner::speed
