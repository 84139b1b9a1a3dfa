// tvplan — the unrated sections of one moved trajectory, offered to the other threads of a batch
// of moves rated ahead (move_section.cpp's rate_ahead; our parallel extension of section 8.2.1).
//
// In a batch each thread rates whole moved trajectories, one per thread, in list order. Every
// move before the earliest accepted one is needed; those after it are dropped. A thread whose
// move is done would otherwise take the next move of the list — useless if an earlier one in
// flight is accepted (the scan then starts again from the new anchor). Instead it first helps
// the earlier moves still being rated in their full phase (rate_bounded): it takes their
// remaining sections one by one, as the planning thread's helpers do for a single trajectory.
// Those moves are needed whatever happens, and the batch cannot end before they are decided.
// Sections shared this way are rated exactly as they would be alone (RatingBound), and whether
// the move is rejected does not depend on who rated which section (rate_bounded).
#pragma once

#include <atomic>
#include <condition_variable>
#include <functional>
#include <mutex>

#include "planner/rated_trajectory.h"

namespace tvplan {

class SectionShare {
 public:
  /// Rates sections of the offered trajectory on worker w until none is left to take.
  using Help = std::function<void(const Worker&)>;

  /// Offers `help` (kept by reference until withdraw()).
  void offer(const Help& help);
  /// Ends the offer and waits until every thread that took it has returned, so that nothing
  /// `help` refers to is destroyed while it runs.
  void withdraw();
  /// Runs the offered help on worker w, if there is an offer; returns whether there was.
  bool help(const Worker& w);

 private:
  std::mutex mutex_;
  std::condition_variable idle_;
  std::atomic<bool> offered_{false};  ///< read without the lock first: most calls find no offer
  const Help* help_ = nullptr;
  int helping_ = 0;
};

inline void SectionShare::offer(const Help& help) {
  std::lock_guard<std::mutex> lock(mutex_);
  help_ = &help;
  offered_ = true;
}

inline void SectionShare::withdraw() {
  std::unique_lock<std::mutex> lock(mutex_);
  help_ = nullptr;
  offered_ = false;
  idle_.wait(lock, [this] { return helping_ == 0; });
}

inline bool SectionShare::help(const Worker& w) {
  if (!offered_) return false;
  const Help* help = nullptr;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!help_) return false;
    help = help_;
    ++helping_;
  }
  struct Leave {  // also when the help throws: withdraw() must not wait for ever
    SectionShare& share;
    ~Leave() {
      {
        std::lock_guard<std::mutex> lock(share.mutex_);
        --share.helping_;
      }
      share.idle_.notify_all();
    }
  } leave{*this};
  (*help)(w);
  return true;
}

}  // namespace tvplan
