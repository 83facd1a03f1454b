// A stateful wind source's dynamic state as a step transaction (the
// contract of wind/source.hpp: begin_step proposes, end_step keeps or
// drops). Two copies of the source's record: kept(), what the last step
// that succeeded (or a reset, or a restore) left; working(), what the step
// in progress changes and what the source's evaluations read. Between
// steps the two are equal.
#ifndef CHUTEDYN_WIND_STEP_STATE_HPP
#define CHUTEDYN_WIND_STEP_STATE_HPP

namespace chutedyn {

template <class Record>
class StepState {
 public:
  // Both copies to r (init, reset).
  void reset(const Record& r) {
    kept_ = r;
    working_ = kept_;
  }
  // Starts a step from what the last successful one left; the step then
  // changes the returned working copy only.
  Record& begin() {
    working_ = kept_;
    return working_;
  }
  // Ends the step: keeps the working copy, or goes back to the kept one.
  void end(bool step_succeeded) {
    if (step_succeeded) {
      kept_ = working_;
    } else {
      working_ = kept_;
    }
  }
  const Record& working() const { return working_; }
  Record& working() { return working_; }
  const Record& kept() const { return kept_; }
  // What a snapshot carries; after writing into it (a restore), loaded()
  // makes it the working copy too.
  Record& kept() { return kept_; }
  void loaded() { working_ = kept_; }

 private:
  Record kept_{};
  Record working_{};
};

}  // namespace chutedyn

#endif  // CHUTEDYN_WIND_STEP_STATE_HPP
