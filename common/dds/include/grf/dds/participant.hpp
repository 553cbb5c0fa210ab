#pragma once
// A DomainParticipant created from one of the XML profiles of deploy/fastdds/, with its one
// publisher and one subscriber, and the topics it uses.
//
// The profile file is `<transport>.xml` (run.transport: star | shm | udp | discovery | secure)
// and defines the participant profile `grf_<transport>`. The profile directory is
// $GRF_FASTDDS_PROFILES when set, else an installed tree's share/grf-swarm/fastdds, else the
// deploy/fastdds directory of the source tree this was built from (grf/install_paths.hpp).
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

#include "grf/dds/topics.hpp"

#include <fastdds/dds/domain/DomainParticipantListener.hpp>

#include <array>
#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <string>
#include <vector>

namespace grf::dds {

class DdsError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The directory of the XML profiles (grf::fastddsProfileDirectory: $GRF_FASTDDS_PROFILES, an
/// installed tree's share/grf-swarm/fastdds, or the source tree's deploy/fastdds).
/// Throws DdsError naming every place looked at when none exists.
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
  std::string transport = "shm";  ///< profile: shm | udp | discovery | secure | star
  std::uint32_t domain = 0;
  std::string name = "grf";  ///< participant name, as discovery tools show it
  /// RTPS participant id (selects the ports; unique per host and domain), or -1: the first
  /// free one. The processes of a run use fixed ids (participantIdFor): with automatic ids,
  /// participants created at the same moment race for the same ports and one of them can end
  /// up with the metatraffic port of one id and the user port of another, and never complete
  /// discovery with some peer (seen with 20 agents started together).
  std::int32_t participant_id = -1;
  /// With run.transport "star", whom the participant announces itself to (see
  /// deploy/fastdds/star.xml; hosts at $GRF_WORLD_HOST, default 127.0.0.1): the agent of robot r
  /// to the world's and the monitor's participants of r's block (blockOf), the monitor's main
  /// participant to the world's, a tool to both of every block up to kToolBlocks; the world's
  /// participants and the monitor's block participants wait to be called. Agents never
  /// discover each other. Ignored by the other transports.
  Role role = Role::Tool;
  /// Agent: its robot id. World or monitor: the block this participant serves (0: the main one).
  std::uint32_t index = 0;
};

/// Robots come in blocks of kRobotsPerBlock consecutive ids. With run.transport "star", the
/// world and the monitor give every block a participant of its own (ParticipantHubs, hubs.hpp),
/// and an agent discovers only its block's two: one more agent then costs the same whatever the
/// swarm size. Fast DDS 2.9 makes a participant re-send its announcement to every participant it
/// knows whenever it discovers a new one, and heartbeat every endpoint-discovery reader whenever
/// a new one joins: one world participant for all agents makes discovery O(N^2) (150 agents:
/// ~1 000 discovery packets received by each agent, 17-18 s until all were present, against
/// 9-11 s for three 50-agent swarms at once). A block holds whole robot partitions (topics.hpp).
inline constexpr std::uint32_t kRobotsPerBlock = 64;
static_assert(kRobotsPerBlock % topics::kRobotsPerPartition == 0, "a block holds whole robot partitions");
/// The block of robot `robot`.
inline std::uint32_t blockOf(std::uint32_t robot) { return robot / kRobotsPerBlock; }
/// How many blocks a swarm of `robots` robots has (at least 1).
inline std::uint32_t blockCount(std::uint32_t robots) {
  return robots <= kRobotsPerBlock ? 1u : (robots + kRobotsPerBlock - 1) / kRobotsPerBlock;
}
/// A tool (grf-probe) announces itself to the world and monitor participants of the first
/// kToolBlocks blocks (swarms up to kToolBlocks * kRobotsPerBlock robots).
inline constexpr std::uint32_t kToolBlocks = 16;

/// Fixed participant ids, so that participants started in the same instant never race for
/// ports, for any swarm size. Block k owns the ids 67 k .. 67 k + 66: its world participant 67 k,
/// its monitor participant 67 k + 1, and its robots' agents from 67 k + 3 (robot r: 67 (r / 64)
/// + 3 + r % 64); id 2 is a tool's (grf-probe). For world and monitor `index` is the block, for
/// an agent the robot. Fast DDS derives the ports from the id (7400 + 250 domain + 10 + 2 id,
/// +1 for user data), so a swarm of more than 114 robots also uses port numbers of the next
/// domains' ranges: two runs on one host must have domains at least domainSpan(robots) apart.
/// Throws DdsError when a port would pass 65535.
std::int32_t participantIdFor(Role role, std::uint32_t index, std::uint32_t domain);

/// The participant name of a run's process, as discovery tools show it and peersNamed() finds
/// it: "grf-world", "grf-monitor", "grf-agent-<index>" (the robot), "grf-tool". A world's or
/// monitor's block participants add "/<block>" (hubs.hpp).
std::string participantName(Role role, std::uint32_t index = 0);

/// How many consecutive domains' port ranges a run of `robots` agents occupies on one host
/// (1 up to 114 robots, 2 up to 233, 3 up to 352, ...).
std::uint32_t domainSpan(std::uint32_t robots);

/// The Discovery Server list of $ROS_DISCOVERY_SERVER ("host:port;host:port", position = id),
/// applied to a CLIENT participant's QoS. Returns false (QoS untouched) when the variable is
/// unset or empty; throws DdsError when it cannot be parsed.
bool applyDiscoveryServerEnv(eprosima::fastdds::dds::DomainParticipantQos& qos, const char* value);

/// DDS-Security (run.transport "secure"): the files of one process's identity, as made by
/// security/grf-security. The folder is $GRF_SECURITY_DIR/<identity> (a swarm's credential
/// tree, as on one host or under grf-launch --security), or $GRF_SECURITY_DIR itself when it
/// holds cert.pem (a robot's companion computer, which holds its own identity only).
struct SecurityFiles {
  std::filesystem::path folder;
  std::filesystem::path identity_ca, cert, key, permissions_ca, governance, permissions;
};
/// A process's identity name: "world", "monitor", "agent-<robot>"; a tool (grf-probe) takes
/// $GRF_SECURITY_IDENTITY, else "observer" (read-only).
std::string securityIdentity(Role role, std::uint32_t index);
/// The files of `identity` under `dir` (see SecurityFiles); throws DdsError naming the
/// folder or file that is missing.
SecurityFiles securityFiles(const std::filesystem::path& dir, const std::string& identity);

/// How the remote participants this process met authenticated (DDS-Security), over all its
/// participants: with authentication on, one that fails (no certificate, another CA's, an
/// expired one) is counted here, logged, and never matched.
struct AuthenticationCounts {
  std::uint64_t authorized = 0;
  std::uint64_t unauthorized = 0;
};
AuthenticationCounts authenticationCounts();

/// Which robot each remote writer of an agent topic writes for: the robot of its agent
/// partition (topics::agentPartition), learnt from discovery, process-wide (writer GUIDs are
/// unique). Fast DDS announces a remote writer to the participant listener before it pairs it
/// with any local reader (PDP::addWriterProxyData, 2.9.1), so a writer's robot is known before
/// any of its samples can arrive. In a secure run the partition is what the writer's signed
/// permissions allow, so a sample whose robot id is not its writer's robot comes from another
/// robot's credentials, and is dropped (Reject::ForeignWriter).
class WriterRobots {
 public:
  static WriterRobots& instance();
  void note(const eprosima::fastrtps::rtps::GUID_t& writer, const std::vector<std::string>& partitions);
  /// The robot of the writer with this publication handle; -1 when the writer is unknown or
  /// writes in no single robot's partition.
  std::int64_t robotOf(const eprosima::fastrtps::rtps::InstanceHandle_t& writer) const;

 private:
  mutable std::mutex mu_;
  std::map<std::array<std::uint8_t, 16>, std::int64_t> robots_;
};

/// Whether the sample with this writer handle may carry robot `robot`'s id: its writer writes
/// in that robot's agent partition (WriterRobots).
inline bool writtenForRobot(const eprosima::fastrtps::rtps::InstanceHandle_t& writer, std::uint32_t robot) {
  return WriterRobots::instance().robotOf(writer) == static_cast<std::int64_t>(robot);
}

/// The remote participants a participant knows, by name (its DomainParticipantListener); it
/// also feeds WriterRobots and the authentication counts.
class PeerRegistry final : public eprosima::fastdds::dds::DomainParticipantListener {
 public:
  void on_participant_discovery(eprosima::fastdds::dds::DomainParticipant*,
                                eprosima::fastrtps::rtps::ParticipantDiscoveryInfo&& info) override;
  void on_publisher_discovery(eprosima::fastdds::dds::DomainParticipant*,
                              eprosima::fastrtps::rtps::WriterDiscoveryInfo&& info) override;
  void onParticipantAuthentication(eprosima::fastdds::dds::DomainParticipant*,
                                   eprosima::fastrtps::rtps::ParticipantAuthenticationInfo&& info) override;
  /// How many known remote participants have a name starting with `prefix`.
  std::size_t countNamed(const std::string& prefix) const;

 private:
  mutable std::mutex mu_;
  std::map<eprosima::fastrtps::rtps::GUID_t, std::string> peers_;
};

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
  /// Known remote participants whose name starts with `prefix` ("grf-world": the world's).
  std::size_t peersNamed(const std::string& prefix) const { return peers_->countNamed(prefix); }

  /// The topic `name` of type T (its PubSubType registered on first use); one per name.
  template <class PubSubType>
  eprosima::fastdds::dds::Topic* topic(const char* name) {
    eprosima::fastdds::dds::TypeSupport type(new PubSubType());
    return topic(name, type);
  }

  /// A content-filtered view of `topic` (DDS-SQL expression with %0.. parameters).
  eprosima::fastdds::dds::ContentFilteredTopic* filteredTopic(eprosima::fastdds::dds::Topic* topic,
                                                              const std::string& name, const std::string& expression,
                                                              const std::vector<std::string>& parameters);

 private:
  eprosima::fastdds::dds::Topic* topic(const char* name, eprosima::fastdds::dds::TypeSupport& type);

  ParticipantOptions options_;
  std::unique_ptr<PeerRegistry> peers_ = std::make_unique<PeerRegistry>();
  eprosima::fastdds::dds::DomainParticipant* participant_ = nullptr;
  eprosima::fastdds::dds::Publisher* publisher_ = nullptr;
  eprosima::fastdds::dds::Subscriber* subscriber_ = nullptr;
  std::map<std::string, eprosima::fastdds::dds::Publisher*> partition_publishers_;
  std::map<std::string, eprosima::fastdds::dds::Subscriber*> partition_subscribers_;
  std::map<std::string, eprosima::fastdds::dds::Topic*> topics_;
};

}  // namespace grf::dds
