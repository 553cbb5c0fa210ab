#include "grf/dds/hubs.hpp"

#include "grf/scenario.hpp"

namespace grf::dds {

ParticipantHubs::ParticipantHubs(ParticipantOptions main, std::uint32_t robots) : main_(std::move(main)) {
  extendTo(robots);
}

void ParticipantHubs::extendTo(std::uint32_t robots) {
  const std::uint32_t blocks = transport::isStar(main_.transport) ? blockCount(robots) : 1;
  for (std::uint32_t k = static_cast<std::uint32_t>(participants_.size()); k < blocks; ++k) {
    ParticipantOptions o = main_;
    o.index = k;
    o.participant_id = participantIdFor(main_.role, k, main_.domain);
    if (k > 0) o.name = main_.name + "/" + std::to_string(k);
    participants_.push_back(std::make_unique<Participant>(o));
  }
}

}  // namespace grf::dds
