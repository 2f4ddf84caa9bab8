#pragma once
// TAMER's credit assignment (Knox's thesis, as in learner-algorithms.md 3.3
// and BURLAP's UniformCreditAssignmentPDF): a press at t_h was caused by
// what the participant saw a delay d earlier, d ~ f_delay. The credit of an
// action event shown during [t_start, t_end] is the probability that
// t_h - d falls inside it:
//
//   c = integral of f_delay(d) over d in [t_h - t_end, t_h - t_start]
//
// (BURLAP writes the same integral over negative offsets t - t_h.)

namespace clicker::learner::baselines {

// f_delay uniform on [lower, upper] seconds. The default 0.2-0.8 s is the
// window usually attributed to Knox; learner-algorithms.md 5 marks it
// unverified (K-CAP 2009 used 0.2-0.6 s for Mountain Car).
struct UniformDelay {
    double lower = 0.2;
    double upper = 0.8;
};

// Throws std::invalid_argument unless 0 <= lower < upper.
void validate(const UniformDelay& delay);

// The credit above: (min(t_h - t_start, upper) - max(t_h - t_end, lower)) /
// (upper - lower), or 0 when the intervals do not overlap. Throws
// std::invalid_argument for t_end < t_start.
[[nodiscard]] double credit(const UniformDelay& delay, double t_start, double t_end, double t_press);

} // namespace clicker::learner::baselines
