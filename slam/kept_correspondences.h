// Correspondences kept between matchings, as LOAM's odometry keeps its correspondences for several
// iterations: a feature that has moved less than a small distance since its line or plane was
// looked for keeps it (the same patch of surface), and only the others are looked up again.
// Features are named by their index and checked by their time, so a set that grows by appending
// (the sweep so far) keeps what it had.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "slam/registration.h"

namespace nodlab::slam {

class KeptCorrespondences {
 public:
  // The correspondence of feature i (seen at t_s), now at q: kept if this feature was looked up
  // within rematch_m of q, else found anew by find(&c) (true when found). Null when none.
  template <typename Find>
  const Correspondence* Get(size_t i, double t_s, const Eigen::Vector3d& q, double rematch_m,
                            const Find& find) {
    if (i >= t_s_.size()) {
      t_s_.resize(i + 1, kNever);
      found_.resize(i + 1, false);
      queried_.resize(i + 1);
      correspondence_.resize(i + 1);
    }
    if (t_s_[i] != t_s || (q - queried_[i]).squaredNorm() >= rematch_m * rematch_m) {
      const bool had = found_[i];
      const Correspondence before = correspondence_[i];
      found_[i] = find(&correspondence_[i]);
      changed_ =
          changed_ || had != found_[i] || (found_[i] && !SameTarget(before, correspondence_[i]));
      t_s_[i] = t_s;
      queried_[i] = q;
    }
    return found_[i] ? &correspondence_[i] : nullptr;
  }
  void Clear() { *this = KeptCorrespondences(); }

  // Whether any Get since StartMatching() gave another line or plane than the one before: a
  // matching that changed nothing yields the very correspondences the last one did. Solving them
  // again from that solve's answer would run the same bisquare schedule from (nearly) the same
  // start; in the traces looked at it came back to the same answer, but it is not guaranteed to
  // the last bit, which is why stopping there changed results slightly.
  void StartMatching() { changed_ = false; }
  bool changed() const { return changed_; }

 private:
  static bool SameTarget(const Correspondence& a, const Correspondence& b) {
    return a.kind == b.kind && a.anchor == b.anchor && a.axis == b.axis;
  }
  static constexpr double kNever = -1e300;  // no feature's time
  std::vector<double> t_s_;
  std::vector<bool> found_;
  std::vector<Eigen::Vector3d> queried_;
  std::vector<Correspondence> correspondence_;
  bool changed_ = false;
};

}  // namespace nodlab::slam
