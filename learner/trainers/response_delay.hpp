#pragma once
// How long after an action a simulated trainer's press arrives. The default
// is the K-CAP 2009 Tetris fit, Gamma(k = 2, theta = 0.28 s) (mean 0.56 s),
// clipped to [0.2, 2] s (learner-algorithms.md section 5).

#include "learner/core/types.hpp"

namespace clicker::learner::trainers {

class ResponseDelay {
public:
    // Gamma(shape, scale) seconds, clipped to [clip_low, clip_high].
    // Throws std::invalid_argument unless shape, scale > 0 and
    // 0 <= clip_low <= clip_high.
    [[nodiscard]] static ResponseDelay gamma(double shape = 2.0, double scale = 0.28, double clip_low = 0.2,
                                             double clip_high = 2.0);
    // Uniform on [low, high] seconds; throws unless 0 <= low <= high.
    [[nodiscard]] static ResponseDelay uniform(double low, double high);

    // One delay in seconds.
    [[nodiscard]] double sample(Rng& rng) const;

    [[nodiscard]] bool is_gamma() const { return kind_ == Kind::gamma; }
    [[nodiscard]] double low() const { return low_; }
    [[nodiscard]] double high() const { return high_; }

private:
    enum class Kind { gamma, uniform };
    ResponseDelay(Kind kind, double a, double b, double low, double high)
        : kind_(kind), a_(a), b_(b), low_(low), high_(high) {}

    Kind kind_;
    double a_; // gamma shape (unused for uniform)
    double b_; // gamma scale (unused for uniform)
    double low_;
    double high_;
};

} // namespace clicker::learner::trainers
