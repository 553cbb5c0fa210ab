#pragma once
// A DomainParticipant created from one of the XML profiles of deploy/fastdds/, with its one
// publisher and one subscriber, and the topics it uses.
//
// The profile file is `<transport>.xml` (run.transport: shm | udp | discovery | secure) and
// defines the participant profile `grf_<transport>`. The profile directory is $GRF_FASTDDS_PROFILES
// when set, else the deploy/fastdds directory of the source tree this was built from.
// The file is loaded with DomainParticipantFactory::load_XML_profiles_file and the QoS read
// from the profile by name before the participant is created (a default-profile file given by
// FASTRTPS_DEFAULT_PROFILES_FILE would be silently ignored otherwise, shared/notes/fastdds-2.9.md).

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/ContentFilteredTopic.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include <cstdint>
#include <filesystem>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace grf::dds {

class DdsError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The directory of the XML profiles ($GRF_FASTDDS_PROFILES, else the compiled-in path).
/// Throws DdsError naming both when it does not exist.
std::filesystem::path profileDirectory();

/// The XML file of a transport profile; throws DdsError when it is missing.
std::filesystem::path profileFile(const std::string& transport);

/// Must run before any participant exists: registers the generated TypeObjects (needed by
/// ContentFilteredTopic). Called by the Participant constructor; idempotent and thread-safe.
void registerTypes();

/// What a process is in a run: it decides the participant id and, with run.transport "star",
/// whom the participant announces itself to.
enum class Role { World, Monitor, Tool, Agent };

struct ParticipantOptions {
  std::string transport = "shm";  ///< profile: shm | udp | discovery | secure
  std::uint32_t domain = 0;
  std::string name = "grf";       ///< participant name, as discovery tools show it
  /// RTPS participant id (selects the ports; unique per host and domain), or -1: the first
  /// free one. The processes of a run use fixed ids (participantIdFor): with automatic ids,
  /// participants created at the same moment race for the same ports and one of them can end
  /// up with the metatraffic port of one id and the user port of another, and never complete
  /// discovery with some peer (seen with 20 agents started together).
  std::int32_t participant_id = -1;
  /// With run.transport "star": the monitor announces itself to the world only, agents and
  /// tools to the world and the monitor only (at $GRF_WORLD_HOST, default 127.0.0.1), so agents
  /// never discover each other (see deploy/fastdds/star.xml). Ignored by the other transports.
  Role role = Role::Tool;
};

/// Fixed participant ids, so that participants started in the same instant never race for
/// ports: world 0, monitor 1, a tool (grf-probe) 2, the agent of robot r 3 + r, for any swarm
/// size. Fast DDS derives the ports from the id (7400 + 250 domain + 10 + 2 id, +1 for user
/// data), so a swarm of more than 117 robots also uses port numbers of the next domains' ranges:
/// two runs on one host must have domains at least domainSpan(robots) apart. Throws DdsError
/// when a port would pass 65535.
std::int32_t participantIdFor(Role role, std::uint32_t robot, std::uint32_t domain);

/// How many consecutive domains' port ranges a run of `robots` agents occupies on one host
/// (1 up to 117 robots, 2 up to 242, ...).
std::uint32_t domainSpan(std::uint32_t robots);

/// The Discovery Server list of $ROS_DISCOVERY_SERVER ("host:port;host:port", position = id),
/// applied to a CLIENT participant's QoS. Returns false (QoS untouched) when the variable is
/// unset or empty; throws DdsError when it cannot be parsed.
bool applyDiscoveryServerEnv(eprosima::fastdds::dds::DomainParticipantQos& qos, const char* value);

class Participant {
 public:
  explicit Participant(const ParticipantOptions& options);
  ~Participant();
  Participant(const Participant&) = delete;
  Participant& operator=(const Participant&) = delete;

  eprosima::fastdds::dds::DomainParticipant* get() const { return participant_; }
  /// The publisher (subscriber) of the DDS partition `partition`, made on first use; the
  /// default partition for "". Endpoints of different partitions never match.
  eprosima::fastdds::dds::Publisher* publisher(const std::string& partition = {});
  eprosima::fastdds::dds::Subscriber* subscriber(const std::string& partition = {});
  const ParticipantOptions& options() const { return options_; }

  /// The topic `name` of type T (its PubSubType registered on first use); one per name.
  template <class PubSubType>
  eprosima::fastdds::dds::Topic* topic(const char* name) {
    eprosima::fastdds::dds::TypeSupport type(new PubSubType());
    return topic(name, type);
  }

  /// A content-filtered view of `topic` (DDS-SQL expression with %0.. parameters).
  eprosima::fastdds::dds::ContentFilteredTopic* filteredTopic(eprosima::fastdds::dds::Topic* topic,
                                                              const std::string& name,
                                                              const std::string& expression,
                                                              const std::vector<std::string>& parameters);

 private:
  eprosima::fastdds::dds::Topic* topic(const char* name, eprosima::fastdds::dds::TypeSupport& type);

  ParticipantOptions options_;
  eprosima::fastdds::dds::DomainParticipant* participant_ = nullptr;
  eprosima::fastdds::dds::Publisher* publisher_ = nullptr;
  eprosima::fastdds::dds::Subscriber* subscriber_ = nullptr;
  std::map<std::string, eprosima::fastdds::dds::Publisher*> partition_publishers_;
  std::map<std::string, eprosima::fastdds::dds::Subscriber*> partition_subscribers_;
  std::map<std::string, eprosima::fastdds::dds::Topic*> topics_;
};

}  // namespace grf::dds
