#pragma once
// Typed publish/subscribe helpers: thin templates over DataWriter / DataReader of one generated
// type (PubSubType from fastddsgen, e.g. grf_msgs::SensingPubSubType).
//
// A reader either wakes a Notifier when data arrives (the process's main loop takes the
// samples), or runs an `on_data` callback in the DDS thread that received the data: the
// lock-step hot path (an agent answering its Sensing sample, the world collecting commands, the
// monitor assembling poses) runs there, sparing one thread wake-up per sample, which on this
// machine costs more than the work itself. Callbacks must lock what they share with the main
// loop. Every status a silent failure hides (samples rejected by resource limits, incompatible
// QoS, lost samples) is counted and logged.

#include <fastdds/dds/core/status/SubscriptionMatchedStatus.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/DataWriterListener.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <map>
#include <mutex>
#include <string>
#include <vector>

#include "grf/dds/participant.hpp"
#include "grf/dds/validate.hpp"

namespace grf::dds {

/// A sample of an agent topic (grf/cmd, grf/state, grf/status) checked for its content
/// (`content`, from check*) and then for its writer: Reject::ForeignWriter when the writer does
/// not write in robot `robot`'s agent partition (WriterRobots).
inline Reject checkWriter(Reject content, const eprosima::fastrtps::rtps::InstanceHandle_t& writer,
                          std::uint32_t robot) {
  if (content != Reject::None) return content;
  return writtenForRobot(writer, robot) ? Reject::None : Reject::ForeignWriter;
}

/// Wakes a main loop when any of its readers or writers has news. Race-free use:
///   auto seen = n.generation(); ...take everything...; n.wait(seen, timeout);
class Notifier {
 public:
  void notify() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      ++generation_;
    }
    cv_.notify_all();
  }
  std::uint64_t generation() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return generation_;
  }
  /// Returns as soon as the generation differs from `seen`, or after `timeout`.
  template <class Rep, class Period>
  std::uint64_t wait(std::uint64_t seen, std::chrono::duration<Rep, Period> timeout) {
    std::unique_lock<std::mutex> lock(mutex_);
    cv_.wait_for(lock, timeout, [&] { return generation_ != seen; });
    return generation_;
  }

 private:
  mutable std::mutex mutex_;
  std::condition_variable cv_;
  std::uint64_t generation_ = 0;
};

/// Counters of what a listener saw; read from any thread.
struct EndpointCounters {
  std::atomic<int> matched{0};       ///< currently matched remote endpoints
  std::atomic<int> ever_matched{0};  ///< total matches so far
  std::atomic<std::uint64_t> incompatible_qos{0};
  std::atomic<std::uint64_t> rejected_by_limits{0};  ///< readers: samples refused by resource limits
  std::atomic<std::uint64_t> lost{0};                ///< readers: samples lost
  std::atomic<std::uint64_t> deadline_missed{0};
  std::atomic<int> alive_writers{0};  ///< readers with liveliness: alive writers
  std::atomic<std::uint64_t> liveliness_lost_events{0};
};

/// The participants whose endpoints are matched with a local one (a GUID prefix is a
/// participant): a match or unmatch from the listener's thread, queries from any.
class MatchedParticipants {
 public:
  void change(const eprosima::fastrtps::rtps::InstanceHandle_t& remote, int count_change);
  bool contains(const eprosima::fastrtps::rtps::GuidPrefix_t& participant) const;
  std::vector<eprosima::fastrtps::rtps::GuidPrefix_t> list() const;

 private:
  mutable std::mutex mutex_;
  std::map<eprosima::fastrtps::rtps::GuidPrefix_t, int> endpoints_;  // matched endpoints per participant
};

namespace detail {

class WriterListener final : public eprosima::fastdds::dds::DataWriterListener {
 public:
  WriterListener(std::string topic, Notifier* notifier) : topic_(std::move(topic)), notifier_(notifier) {}
  void on_publication_matched(eprosima::fastdds::dds::DataWriter*,
                              const eprosima::fastdds::dds::PublicationMatchedStatus& s) override;
  void on_offered_incompatible_qos(eprosima::fastdds::dds::DataWriter*,
                                   const eprosima::fastdds::dds::OfferedIncompatibleQosStatus& s) override;
  void on_offered_deadline_missed(eprosima::fastdds::dds::DataWriter*,
                                  const eprosima::fastdds::dds::OfferedDeadlineMissedStatus&) override {
    ++counters.deadline_missed;
  }
  EndpointCounters counters;
  MatchedParticipants participants;

 private:
  std::string topic_;
  Notifier* notifier_;
};

class ReaderListener final : public eprosima::fastdds::dds::DataReaderListener {
 public:
  ReaderListener(std::string topic, Notifier* notifier, std::function<void()> on_data)
      : topic_(std::move(topic)), notifier_(notifier), on_data_(std::move(on_data)) {}
  void on_data_available(eprosima::fastdds::dds::DataReader*) override {
    if (on_data_) {
      on_data_();
    } else if (notifier_ != nullptr) {
      notifier_->notify();
    }
  }
  void on_subscription_matched(eprosima::fastdds::dds::DataReader*,
                               const eprosima::fastdds::dds::SubscriptionMatchedStatus& s) override;
  void on_requested_incompatible_qos(eprosima::fastdds::dds::DataReader*,
                                     const eprosima::fastdds::dds::RequestedIncompatibleQosStatus& s) override;
  void on_sample_rejected(eprosima::fastdds::dds::DataReader*,
                          const eprosima::fastrtps::SampleRejectedStatus& s) override;
  void on_sample_lost(eprosima::fastdds::dds::DataReader*, const eprosima::fastdds::dds::SampleLostStatus& s) override;
  void on_requested_deadline_missed(eprosima::fastdds::dds::DataReader*,
                                    const eprosima::fastrtps::RequestedDeadlineMissedStatus&) override {
    ++counters.deadline_missed;
    if (notifier_ != nullptr) notifier_->notify();
  }
  void on_liveliness_changed(eprosima::fastdds::dds::DataReader*,
                             const eprosima::fastrtps::LivelinessChangedStatus& s) override;
  EndpointCounters counters;
  MatchedParticipants participants;

 private:
  std::string topic_;
  Notifier* notifier_;
  std::function<void()> on_data_;
};

// `partition`: the DDS partition of the endpoint ("" the default one), see Participant::publisher.
eprosima::fastdds::dds::DataWriter* createWriter(Participant& p, eprosima::fastdds::dds::Topic* topic,
                                                 const eprosima::fastdds::dds::DataWriterQos& qos,
                                                 WriterListener* listener, const std::string& partition);
eprosima::fastdds::dds::DataReader* createReader(Participant& p, eprosima::fastdds::dds::TopicDescription* topic,
                                                 const eprosima::fastdds::dds::DataReaderQos& qos,
                                                 ReaderListener* listener, const std::string& partition);
void deleteWriter(Participant& p, eprosima::fastdds::dds::DataWriter* w, const std::string& partition);
void deleteReader(Participant& p, eprosima::fastdds::dds::DataReader* r, const std::string& partition);

}  // namespace detail

/// A DataWriter of PubSubType::type samples.
template <class PubSubType>
class Writer {
 public:
  using Sample = typename PubSubType::type;

  /// In the DDS partition `partition` ("" the default one; see topics::robotPartition).
  Writer(Participant& p, const char* topic_name, const eprosima::fastdds::dds::DataWriterQos& qos,
         Notifier* notifier = nullptr, std::string partition = {})
      : participant_(p), partition_(std::move(partition)), listener_(topic_name, notifier) {
    writer_ = detail::createWriter(p, p.topic<PubSubType>(topic_name), qos, &listener_, partition_);
  }
  ~Writer() { detail::deleteWriter(participant_, writer_, partition_); }
  Writer(const Writer&) = delete;
  Writer& operator=(const Writer&) = delete;

  /// Publishes one sample; false (and nothing sent) when DDS refuses it.
  bool write(const Sample& sample) { return writer_->write(const_cast<Sample*>(&sample)); }

  /// Disposes the instance of a keyed sample (readers see NOT_ALIVE_DISPOSED).
  bool dispose(const Sample& sample) {
    return writer_->dispose(const_cast<Sample*>(&sample), eprosima::fastrtps::rtps::c_InstanceHandle_Unknown) ==
           eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK;
  }

  /// Blocks until every matched reliable reader acknowledged everything, or the timeout.
  bool waitForAcknowledgments(double seconds) {
    return writer_->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(seconds)) ==
           eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK;
  }

  int matched() const { return listener_.counters.matched.load(); }
  const EndpointCounters& counters() const { return listener_.counters; }
  /// The participants of the readers matched now.
  const MatchedParticipants& matchedParticipants() const { return listener_.participants; }
  eprosima::fastdds::dds::DataWriter* get() const { return writer_; }

 private:
  Participant& participant_;
  std::string partition_;
  detail::WriterListener listener_;
  eprosima::fastdds::dds::DataWriter* writer_ = nullptr;
};

/// A DataReader of PubSubType::type samples, on a topic or a content-filtered topic.
template <class PubSubType>
class Reader {
 public:
  using Sample = typename PubSubType::type;

  /// On the topic `topic_name`, in the DDS partition `partition` ("" the default one;
  /// topics::kAnyRobotPartition for what agents write). With `on_data`, arriving data runs it in
  /// the DDS thread instead of waking `notifier` (which still hears of matches and liveliness
  /// changes).
  Reader(Participant& p, const char* topic_name, const eprosima::fastdds::dds::DataReaderQos& qos,
         Notifier* notifier = nullptr, std::function<void()> on_data = {}, std::string partition = {})
      : participant_(p), partition_(std::move(partition)), listener_(topic_name, notifier, std::move(on_data)) {
    reader_ = detail::createReader(p, p.topic<PubSubType>(topic_name), qos, &listener_, partition_);
  }
  /// On a ContentFilteredTopic (made with Participant::filteredTopic), in the DDS partition
  /// `partition` ("" the default one; see topics::robotPartition).
  Reader(Participant& p, eprosima::fastdds::dds::ContentFilteredTopic* filtered,
         const eprosima::fastdds::dds::DataReaderQos& qos, Notifier* notifier = nullptr,
         std::function<void()> on_data = {}, std::string partition = {})
      : participant_(p),
        partition_(std::move(partition)),
        listener_(filtered->get_name(), notifier, std::move(on_data)) {
    reader_ = detail::createReader(p, filtered, qos, &listener_, partition_);
  }
  /// Must not run while holding a lock that `on_data` takes (the callback may be running).
  ~Reader() { detail::deleteReader(participant_, reader_, partition_); }
  Reader(const Reader&) = delete;
  Reader& operator=(const Reader&) = delete;

  /// Takes the next sample (valid data or an instance-state change, see info.valid_data).
  bool take(Sample& sample, eprosima::fastdds::dds::SampleInfo& info) {
    return reader_->take_next_sample(&sample, &info) == eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK;
  }

  int matched() const { return listener_.counters.matched.load(); }
  int everMatched() const { return listener_.counters.ever_matched.load(); }
  /// The participants of the writers matched now.
  const MatchedParticipants& matchedParticipants() const { return listener_.participants; }
  /// Readers with a liveliness lease: whether the matched writers are alive as far as this
  /// reader knows. True until a writer was reported not alive, or every writer unmatched.
  bool writersAlive() const {
    const auto& c = listener_.counters;
    if (c.alive_writers.load() > 0) return true;
    return c.liveliness_lost_events.load() == 0 && !(c.ever_matched.load() > 0 && c.matched.load() == 0);
  }
  const EndpointCounters& counters() const { return listener_.counters; }
  eprosima::fastdds::dds::DataReader* get() const { return reader_; }

 private:
  Participant& participant_;
  std::string partition_;
  detail::ReaderListener listener_;
  eprosima::fastdds::dds::DataReader* reader_ = nullptr;
};

}  // namespace grf::dds
