#include "grf/monitor/frame_assembler.hpp"

#include <algorithm>

namespace grf::monitor {

FrameDecision FrameAssembler::onSwarm(std::uint64_t step, std::uint8_t transmission) {
  FrameDecision d;
  if (recorded_ > 0 && step <= last_step_) {
    const bool copy = step == last_step_ && transmission <= last_transmission_ && transmission != 255;
    d.kind = copy ? FrameDecision::Kind::IgnoreCopy : FrameDecision::Kind::Republish;
    if (!copy) ++republished_;
    if (step == last_step_) last_transmission_ = std::max(last_transmission_, transmission);
    return d;
  }
  last_transmission_ = transmission;
  if (recorded_ > 0 && step > last_step_ + 1) {
    d.given_up_from = last_step_ + 1;
    d.given_up_to = step;
    given_up_ += d.givenUp();
  }
  recorded_ += d.givenUp() + 1;
  last_step_ = step;
  return d;
}

}  // namespace grf::monitor
