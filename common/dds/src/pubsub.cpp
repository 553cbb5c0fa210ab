#include "grf/dds/pubsub.hpp"

#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>

#include <spdlog/spdlog.h>

#include "grf/scenario.hpp"

namespace grf::dds::detail {

namespace fdds = eprosima::fastdds::dds;

namespace {
const char* policyName(fdds::QosPolicyId_t id) {
  switch (id) {
    case fdds::RELIABILITY_QOS_POLICY_ID: return "reliability";
    case fdds::DURABILITY_QOS_POLICY_ID: return "durability";
    case fdds::DEADLINE_QOS_POLICY_ID: return "deadline";
    case fdds::LIVELINESS_QOS_POLICY_ID: return "liveliness";
    case fdds::OWNERSHIP_QOS_POLICY_ID: return "ownership";
    default: return "another policy";
  }
}
}  // namespace

}  // namespace grf::dds::detail

namespace grf::dds {

void MatchedParticipants::change(const eprosima::fastrtps::rtps::InstanceHandle_t& remote, int count_change) {
  if (count_change == 0) return;
  const eprosima::fastrtps::rtps::GuidPrefix_t participant = eprosima::fastrtps::rtps::iHandle2GUID(remote).guidPrefix;
  std::lock_guard<std::mutex> lock(mutex_);
  int& n = endpoints_[participant];
  n += count_change;
  if (n <= 0) endpoints_.erase(participant);
}

bool MatchedParticipants::contains(const eprosima::fastrtps::rtps::GuidPrefix_t& participant) const {
  std::lock_guard<std::mutex> lock(mutex_);
  return endpoints_.count(participant) != 0;
}

std::vector<eprosima::fastrtps::rtps::GuidPrefix_t> MatchedParticipants::list() const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<eprosima::fastrtps::rtps::GuidPrefix_t> out;
  for (const auto& [p, n] : endpoints_) out.push_back(p);
  return out;
}

}  // namespace grf::dds

namespace grf::dds::detail {

void WriterListener::on_publication_matched(fdds::DataWriter*, const fdds::PublicationMatchedStatus& s) {
  participants.change(s.last_subscription_handle, s.current_count_change);
  counters.matched.store(s.current_count);
  if (s.current_count_change > 0) counters.ever_matched += s.current_count_change;
  if (notifier_ != nullptr) notifier_->notify();
}

void WriterListener::on_offered_incompatible_qos(fdds::DataWriter*, const fdds::OfferedIncompatibleQosStatus& s) {
  ++counters.incompatible_qos;
  spdlog::error(
      "{}: a reader requests an incompatible QoS ({}): not matched; check that every process uses the "
      "same scenario run settings and --status-lease-s",
      topic_, policyName(s.last_policy_id));
}

void ReaderListener::on_subscription_matched(fdds::DataReader*, const fdds::SubscriptionMatchedStatus& s) {
  participants.change(s.last_publication_handle, s.current_count_change);
  counters.matched.store(s.current_count);
  if (s.current_count_change > 0) counters.ever_matched += s.current_count_change;
  if (notifier_ != nullptr) notifier_->notify();
}

void ReaderListener::on_requested_incompatible_qos(fdds::DataReader*, const fdds::RequestedIncompatibleQosStatus& s) {
  ++counters.incompatible_qos;
  spdlog::error(
      "{}: a writer offers an incompatible QoS ({}): not matched; check that every process uses the "
      "same scenario run settings and --status-lease-s",
      topic_, policyName(s.last_policy_id));
}

void ReaderListener::on_sample_rejected(fdds::DataReader*, const eprosima::fastrtps::SampleRejectedStatus& s) {
  const auto before = counters.rejected_by_limits.exchange(s.total_count);
  if (before == 0) {
    spdlog::warn("{}: DDS rejected a sample (resource limits, reason {}); samples are being dropped", topic_,
                 static_cast<int>(s.last_reason));
  }
}

void ReaderListener::on_sample_lost(fdds::DataReader*, const fdds::SampleLostStatus& s) {
  counters.lost.store(static_cast<std::uint64_t>(s.total_count));
}

void ReaderListener::on_liveliness_changed(fdds::DataReader*, const eprosima::fastrtps::LivelinessChangedStatus& s) {
  counters.alive_writers.store(s.alive_count);
  if (s.not_alive_count_change > 0)
    counters.liveliness_lost_events += static_cast<std::uint64_t>(s.not_alive_count_change);
  if (notifier_ != nullptr) notifier_->notify();
}

namespace {

// Why Fast DDS refused an endpoint, as far as can be told here.
std::string endpointRefusal(const Participant& p, const std::string& partition) {
  const std::string where = partition.empty() ? "" : " in partition '" + partition + "'";
  if (p.options().transport == transport::kSecure) {
    return where + ": refused by DDS-Security: the permissions of identity '" +
           securityIdentity(p.options().role, p.options().index) +
           "' do not allow it (see the Permissions error above; security/README.md lists each identity's grants)";
  }
  return where + " (inconsistent QoS?)";
}

}  // namespace

fdds::DataWriter* createWriter(Participant& p, fdds::Topic* topic, const fdds::DataWriterQos& qos,
                               WriterListener* listener, const std::string& partition) {
  fdds::DataWriter* w = p.publisher(partition)->create_datawriter(topic, qos, listener, fdds::StatusMask::all());
  if (w == nullptr)
    throw DdsError("cannot create a DataWriter on " + topic->get_name() + endpointRefusal(p, partition));
  return w;
}

fdds::DataReader* createReader(Participant& p, fdds::TopicDescription* topic, const fdds::DataReaderQos& qos,
                               ReaderListener* listener, const std::string& partition) {
  fdds::DataReader* r = p.subscriber(partition)->create_datareader(topic, qos, listener, fdds::StatusMask::all());
  if (r == nullptr)
    throw DdsError("cannot create a DataReader on " + topic->get_name() + endpointRefusal(p, partition));
  return r;
}

void deleteWriter(Participant& p, fdds::DataWriter* w, const std::string& partition) {
  if (w == nullptr) return;
  w->set_listener(nullptr);
  p.publisher(partition)->delete_datawriter(w);
}

void deleteReader(Participant& p, fdds::DataReader* r, const std::string& partition) {
  if (r == nullptr) return;
  r->set_listener(nullptr);
  // A reader holds no loans here (take copies), so delete cannot fail for outstanding loans.
  p.subscriber(partition)->delete_datareader(r);
}

}  // namespace grf::dds::detail
