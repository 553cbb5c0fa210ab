#include "grf/dds/participant.hpp"

#include "GrfTypesTypeObject.h"
#include "grf/dds/content_filter.hpp"
#include "grf/install_paths.hpp"
#include "grf/scenario.hpp"

#include <fastdds/rtps/attributes/ServerAttributes.h>
#include <fastdds/rtps/common/Locator.h>
#include <fastrtps/utils/IPLocator.h>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>

#include <fmt/ostream.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <mutex>
#include <set>
#include <system_error>

namespace grf::dds {

namespace fdds = eprosima::fastdds::dds;
using eprosima::fastrtps::types::ReturnCode_t;

std::filesystem::path profileDirectory() {
  try {
    return fastddsProfileDirectory();
  } catch (const InstallPathError& e) {
    throw DdsError(e.what());
  }
}

std::filesystem::path profileFile(const std::string& transport) {
  std::filesystem::path file = profileDirectory() / (transport + ".xml");
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) {
    throw DdsError("Fast DDS profile '" + file.string() + "' for run.transport '" + transport + "' does not exist");
  }
  return file;
}

void registerTypes() {
  static std::once_flag once;
  std::call_once(once, [] { registerGrfTypesTypes(); });
}

bool applyDiscoveryServerEnv(fdds::DomainParticipantQos& qos, const char* value) {
  if (value == nullptr || *value == '\0') return false;
  eprosima::fastdds::rtps::RemoteServerList_t servers;
  if (!eprosima::fastdds::rtps::load_environment_server_info(value, servers) || servers.empty()) {
    throw DdsError(std::string("cannot parse ROS_DISCOVERY_SERVER='") + value +
                   "' (expected host:port entries separated by ';', position = server id)");
  }
  auto& discovery = qos.wire_protocol().builtin.discovery_config;
  discovery.discoveryProtocol = eprosima::fastrtps::rtps::DiscoveryProtocol::CLIENT;
  discovery.m_DiscoveryServers = servers;
  return true;
}

namespace {

// World, monitor, (tool), then the block's agents.
constexpr std::uint64_t kIdsPerBlock = 3 + kRobotsPerBlock;

std::uint64_t rawParticipantId(Role role, std::uint32_t index) {
  switch (role) {
    case Role::World: return kIdsPerBlock * index;
    case Role::Monitor: return kIdsPerBlock * index + 1;
    case Role::Tool: return 2;
    case Role::Agent: break;
  }
  return kIdsPerBlock * blockOf(index) + 3 + index % kRobotsPerBlock;
}

}  // namespace

std::int32_t participantIdFor(Role role, std::uint32_t index, std::uint32_t domain) {
  // RTPS well-known ports (the default PortParameters): user unicast of participant id p in
  // domain d is 7400 + 250 d + 11 + 2 p, which must be a port number. Large ids use ports of
  // the next domains' ranges: see participant.hpp.
  const std::uint64_t base = 7400ull + 250ull * domain + 11ull;
  const std::uint64_t id = rawParticipantId(role, index);
  if (base + 2 * id > 65535) {
    const std::string who = role == Role::Agent     ? "robot " + std::to_string(index)
                            : role == Role::World   ? "the world (block " + std::to_string(index) + ")"
                            : role == Role::Monitor ? "the monitor (block " + std::to_string(index) + ")"
                                                    : "this process";
    throw DdsError("no RTPS participant id for " + who + " in domain " + std::to_string(domain) +
                   ": its ports would pass 65535 (use a smaller run.domain)");
  }
  return static_cast<std::int32_t>(id);
}

std::string participantName(Role role, std::uint32_t index) {
  switch (role) {
    case Role::World: return "grf-world";
    case Role::Monitor: return "grf-monitor";
    case Role::Tool: return "grf-tool";
    case Role::Agent: break;
  }
  return "grf-agent-" + std::to_string(index);
}

std::uint32_t domainSpan(std::uint32_t robots) {
  // The highest id is the last robot's agent (or, with no robot, the tool's); its user port
  // offset is 11 + 2 id, within 250 per domain.
  const std::uint64_t last = robots == 0 ? 2 : rawParticipantId(Role::Agent, robots - 1);
  return static_cast<std::uint32_t>((11ull + 2ull * last) / 250 + 1);
}

namespace {

std::uint32_t metatrafficUnicastPort(std::uint32_t domain, std::int32_t participant_id) {
  return 7400u + 250u * domain + 10u + 2u * static_cast<std::uint32_t>(participant_id);
}

// run.transport "star": whom this participant sends its participant announcements to (see
// ParticipantOptions::role). Agents thus discover only their block's world and monitor
// participants: discovery costs O(N), not O(N^2), and no server is needed.
void applyStarPeers(fdds::DomainParticipantQos& qos, const ParticipantOptions& options) {
  using eprosima::fastrtps::rtps::IPLocator;
  using eprosima::fastrtps::rtps::Locator_t;
  // Unicast only, on every interface, at the id's port: with a multicast locator in the world's
  // announcement, every agent would send its own announcements to that group, and all agents
  // would discover each other after all (measured: the mesh's discovery time).
  auto& builtin = qos.wire_protocol().builtin;
  if (options.participant_id < 0) throw DdsError("run.transport star needs a fixed participant id");
  Locator_t own;
  own.kind = LOCATOR_KIND_UDPv4;
  IPLocator::setIPv4(own, "0.0.0.0");
  own.port = metatrafficUnicastPort(options.domain, options.participant_id);
  builtin.metatrafficMulticastLocatorList.clear();
  builtin.metatrafficUnicastLocatorList.clear();
  builtin.metatrafficUnicastLocatorList.push_back(own);
  auto& peers = builtin.initialPeersList;
  peers.clear();
  const bool called = options.role == Role::World || (options.role == Role::Monitor && options.index > 0);
  if (called) {
    // Nobody to call: the others call this participant, which answers each of them. (Its own
    // address as the only peer: an empty list would mean the default multicast group.)
    Locator_t self = own;
    IPLocator::setIPv4(self, "127.0.0.1");
    peers.push_back(self);
    return;
  }
  const char* env = std::getenv("GRF_WORLD_HOST");
  const std::string host = env != nullptr && *env != '\0' ? env : "127.0.0.1";
  Locator_t probe;
  if (!IPLocator::setIPv4(probe, host) || IPLocator::isAny(probe)) {
    throw DdsError("GRF_WORLD_HOST='" + host + "' is not an IPv4 address of the world's host");
  }
  auto call = [&](Role role, std::uint32_t block) {
    Locator_t loc;
    loc.kind = LOCATOR_KIND_UDPv4;
    IPLocator::setIPv4(loc, host);
    loc.port = metatrafficUnicastPort(options.domain, participantIdFor(role, block, options.domain));
    peers.push_back(loc);
  };
  switch (options.role) {
    case Role::Monitor: call(Role::World, 0); break;
    case Role::Agent:
      call(Role::World, blockOf(options.index));
      call(Role::Monitor, blockOf(options.index));
      break;
    default:
      for (std::uint32_t k = 0; k < kToolBlocks; ++k) {
        try {
          call(Role::World, k);
          call(Role::Monitor, k);
        } catch (const DdsError&) {
          break;  // the block's ports would pass 65535: no such block in this domain
        }
      }
  }
}

// Loads each profile file once per process (a second load of the same names fails).
void loadProfileFile(const std::filesystem::path& file) {
  static std::mutex mutex;
  static std::set<std::string> loaded;
  std::lock_guard<std::mutex> lock(mutex);
  const std::string key = std::filesystem::weakly_canonical(file).string();
  if (loaded.count(key) != 0) return;
  if (fdds::DomainParticipantFactory::get_instance()->load_XML_profiles_file(key) != ReturnCode_t::RETCODE_OK) {
    throw DdsError("cannot load Fast DDS profile file '" + key + "' (see the Fast DDS XML error above)");
  }
  loaded.insert(key);
}

}  // namespace

std::string securityIdentity(Role role, std::uint32_t index) {
  switch (role) {
    case Role::World: return "world";
    case Role::Monitor: return "monitor";
    case Role::Agent: return "agent-" + std::to_string(index);
    case Role::Tool: break;
  }
  const char* env = std::getenv("GRF_SECURITY_IDENTITY");
  return env != nullptr && *env != '\0' ? env : "observer";
}

SecurityFiles securityFiles(const std::filesystem::path& dir, const std::string& identity) {
  std::error_code ec;
  SecurityFiles f;
  if (std::filesystem::is_directory(dir / identity, ec)) {
    f.folder = dir / identity;
  } else if (std::filesystem::is_regular_file(dir / "cert.pem", ec)) {
    f.folder = dir;
  } else {
    throw DdsError("run.transport secure: no credentials for identity '" + identity + "': neither " +
                   (dir / identity).string() + "/ nor " + (dir / "cert.pem").string() +
                   " exists (make them with grf-security; GRF_SECURITY_DIR or grf-launch --security names the folder)");
  }
  auto need = [&](const char* name) {
    std::filesystem::path file = std::filesystem::absolute(f.folder / name, ec);
    if (!std::filesystem::is_regular_file(file, ec)) {
      throw DdsError("run.transport secure: identity '" + identity + "' lacks " + file.string() +
                     " (grf-security makes identity_ca.pem, cert.pem, key.pem, permissions_ca.pem, governance.p7s "
                     "and permissions.p7s in each identity's folder)");
    }
    return file;
  };
  f.identity_ca = need("identity_ca.pem");
  f.cert = need("cert.pem");
  f.key = need("key.pem");
  f.permissions_ca = need("permissions_ca.pem");
  f.governance = need("governance.p7s");
  f.permissions = need("permissions.p7s");
  return f;
}

namespace {

std::atomic<std::uint64_t> g_authorized{0};
std::atomic<std::uint64_t> g_unauthorized{0};

// The credentials of this process into the secure profile's properties (which name the plugins).
void applySecurity(fdds::DomainParticipantQos& qos, const ParticipantOptions& options) {
  const char* env = std::getenv("GRF_SECURITY_DIR");
  if (env == nullptr || *env == '\0') {
    throw DdsError(
        "run.transport secure needs credentials: set GRF_SECURITY_DIR (grf-launch --security DIR) to a folder made "
        "by grf-security");
  }
  const std::string identity = securityIdentity(options.role, options.index);
  const SecurityFiles f = securityFiles(env, identity);
  auto& props = qos.properties().properties();
  auto set = [&](const std::string& name, const std::filesystem::path& file) {
    const std::string value = "file://" + file.string();  // Fast DDS 2.9 takes file:// URIs only
    for (auto& p : props) {
      if (p.name() == name) {
        p.value() = value;
        return;
      }
    }
    props.emplace_back(name, value);
  };
  set("dds.sec.auth.builtin.PKI-DH.identity_ca", f.identity_ca);
  set("dds.sec.auth.builtin.PKI-DH.identity_certificate", f.cert);
  set("dds.sec.auth.builtin.PKI-DH.private_key", f.key);
  set("dds.sec.access.builtin.Access-Permissions.permissions_ca", f.permissions_ca);
  set("dds.sec.access.builtin.Access-Permissions.governance", f.governance);
  set("dds.sec.access.builtin.Access-Permissions.permissions", f.permissions);
  spdlog::debug("DDS-Security identity '{}' from {}", identity, f.folder.string());
}

std::array<std::uint8_t, 16> handleKey(const eprosima::fastrtps::rtps::InstanceHandle_t& h) {
  std::array<std::uint8_t, 16> k{};
  for (std::size_t i = 0; i < k.size(); ++i) k[i] = h.value[i];
  return k;
}

}  // namespace

AuthenticationCounts authenticationCounts() { return {g_authorized.load(), g_unauthorized.load()}; }

WriterRobots& WriterRobots::instance() {
  static WriterRobots registry;
  return registry;
}

void WriterRobots::note(const eprosima::fastrtps::rtps::GUID_t& writer, const std::vector<std::string>& partitions) {
  std::int64_t robot = -1;
  for (const std::string& p : partitions) {
    const std::int64_t r = topics::robotOfAgentPartition(p);
    if (r < 0) continue;
    robot = robot < 0 ? r : (robot == r ? r : -2);  // two robots' partitions: nobody's
  }
  const std::lock_guard<std::mutex> lock(mu_);
  if (robot < 0) {
    robots_.erase(handleKey(eprosima::fastrtps::rtps::InstanceHandle_t(writer)));
  } else {
    robots_[handleKey(eprosima::fastrtps::rtps::InstanceHandle_t(writer))] = robot;
  }
}

std::int64_t WriterRobots::robotOf(const eprosima::fastrtps::rtps::InstanceHandle_t& writer) const {
  const std::lock_guard<std::mutex> lock(mu_);
  auto it = robots_.find(handleKey(writer));
  return it == robots_.end() ? -1 : it->second;
}

void PeerRegistry::on_publisher_discovery(fdds::DomainParticipant*,
                                          eprosima::fastrtps::rtps::WriterDiscoveryInfo&& info) {
  using Status = eprosima::fastrtps::rtps::WriterDiscoveryInfo::DISCOVERY_STATUS;
  // A removed writer keeps its entry: samples it sent may still be waiting in a reader.
  if (info.status == Status::REMOVED_WRITER) return;
  WriterRobots::instance().note(info.info.guid(), info.info.m_qos.m_partition.getNames());
}

void PeerRegistry::onParticipantAuthentication(fdds::DomainParticipant*,
                                               eprosima::fastrtps::rtps::ParticipantAuthenticationInfo&& info) {
  using Status = eprosima::fastrtps::rtps::ParticipantAuthenticationInfo::AUTHENTICATION_STATUS;
  if (info.status == Status::AUTHORIZED_PARTICIPANT) {
    ++g_authorized;
    spdlog::debug("DDS-Security: participant {} authenticated", fmt::streamed(info.guid));
  } else {
    ++g_unauthorized;
    spdlog::warn(
        "DDS-Security: participant {} failed authentication (no valid certificate of this swarm's CA, or "
        "no permissions): ignored",
        fmt::streamed(info.guid));
  }
}

Participant::Participant(const ParticipantOptions& options) : options_(options) {
  registerTypes();
  const std::filesystem::path file = profileFile(options.transport);
  loadProfileFile(file);
  auto* factory = fdds::DomainParticipantFactory::get_instance();
  const std::string profile = "grf_" + options.transport;
  fdds::DomainParticipantQos qos;
  if (factory->get_participant_qos_from_profile(profile, qos) != ReturnCode_t::RETCODE_OK) {
    throw DdsError("profile file '" + file.string() + "' defines no participant profile '" + profile + "'");
  }
  qos.name(options.name);
  if (options.participant_id >= 0) qos.wire_protocol().participant_id = options.participant_id;
  if (transport::isStar(options.transport)) applyStarPeers(qos, options);
  if (options.transport == transport::kSecure) applySecurity(qos, options);
  if (options.transport == transport::kDiscovery) {
    const char* env = std::getenv("ROS_DISCOVERY_SERVER");
    if (applyDiscoveryServerEnv(qos, env)) {
      spdlog::debug("discovery servers from ROS_DISCOVERY_SERVER={}", env);
    }
  }
  // The listener hears of participants only (no status: every reader's and writer's events stay
  // with their own listeners).
  participant_ = factory->create_participant(options.domain, qos, peers_.get(), fdds::StatusMask::none());
  if (participant_ == nullptr) {
    throw DdsError("cannot create a DDS participant on domain " + std::to_string(options.domain) + " with profile '" +
                   profile + "' of " + file.string());
  }
  // Every participant evaluates grf-swarm's filters cheaply (content_filter.hpp), as a writer
  // for its matched readers and as a reader.
  if (participant_->register_content_filter_factory(kFilterClass, &GrfContentFilterFactory::instance()) !=
      ReturnCode_t::RETCODE_OK) {
    factory->delete_participant(participant_);
    throw DdsError("cannot register the content filter class " + std::string(kFilterClass));
  }
  publisher_ = participant_->create_publisher(fdds::PUBLISHER_QOS_DEFAULT);
  subscriber_ = participant_->create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT);
  if (publisher_ == nullptr || subscriber_ == nullptr) {
    participant_->delete_contained_entities();
    factory->delete_participant(participant_);
    throw DdsError("cannot create the DDS publisher and subscriber");
  }
}

void PeerRegistry::on_participant_discovery(fdds::DomainParticipant*,
                                            eprosima::fastrtps::rtps::ParticipantDiscoveryInfo&& info) {
  using Status = eprosima::fastrtps::rtps::ParticipantDiscoveryInfo::DISCOVERY_STATUS;
  std::lock_guard<std::mutex> lock(mu_);
  switch (info.status) {
    case Status::DISCOVERED_PARTICIPANT:
    case Status::CHANGED_QOS_PARTICIPANT: peers_[info.info.m_guid] = info.info.m_participantName.to_string(); break;
    case Status::REMOVED_PARTICIPANT:
    case Status::DROPPED_PARTICIPANT: peers_.erase(info.info.m_guid); break;
  }
}

std::size_t PeerRegistry::countNamed(const std::string& prefix) const {
  std::lock_guard<std::mutex> lock(mu_);
  std::size_t n = 0;
  for (const auto& [guid, name] : peers_) n += name.compare(0, prefix.size(), prefix) == 0;
  return n;
}

Participant::~Participant() {
  if (participant_ == nullptr) return;
  // Readers and writers owned by Reader/Writer objects are normally gone already; whatever is
  // left goes here, so that the shared-memory segments and ports are released.
  participant_->delete_contained_entities();
  participant_->unregister_content_filter_factory(kFilterClass);
  fdds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
}

fdds::Topic* Participant::topic(const char* name, fdds::TypeSupport& type) {
  auto it = topics_.find(name);
  if (it != topics_.end()) return it->second;
  const std::string& type_name = type.get_type_name();
  // The TypeObject and TypeInformation stay local (the content filters use the registered
  // TypeObjects, nobody needs them on the wire). Sent in discovery, they made every endpoint
  // announcement several kB larger, and /usr/bin/fast-discovery-server 2.9.1 crashed building a
  // DynamicType from them (SIGSEGV in TypeObjectFactory::get_sequence_identifier, measured).
  type->auto_fill_type_object(false);
  type->auto_fill_type_information(false);
  if (participant_->find_type(type_name).empty() && participant_->register_type(type) != ReturnCode_t::RETCODE_OK) {
    throw DdsError("cannot register DDS type " + type_name);
  }
  fdds::Topic* t = participant_->create_topic(name, type_name, fdds::TOPIC_QOS_DEFAULT);
  if (t == nullptr) throw DdsError(std::string("cannot create DDS topic ") + name);
  topics_.emplace(name, t);
  return t;
}

fdds::Publisher* Participant::publisher(const std::string& partition) {
  if (partition.empty()) return publisher_;
  auto it = partition_publishers_.find(partition);
  if (it != partition_publishers_.end()) return it->second;
  fdds::PublisherQos qos = fdds::PUBLISHER_QOS_DEFAULT;
  qos.partition().push_back(partition.c_str());
  fdds::Publisher* pub = participant_->create_publisher(qos);
  if (pub == nullptr) throw DdsError("cannot create a DDS publisher for partition '" + partition + "'");
  partition_publishers_.emplace(partition, pub);
  return pub;
}

fdds::Subscriber* Participant::subscriber(const std::string& partition) {
  if (partition.empty()) return subscriber_;
  auto it = partition_subscribers_.find(partition);
  if (it != partition_subscribers_.end()) return it->second;
  fdds::SubscriberQos qos = fdds::SUBSCRIBER_QOS_DEFAULT;
  qos.partition().push_back(partition.c_str());
  fdds::Subscriber* sub = participant_->create_subscriber(qos);
  if (sub == nullptr) throw DdsError("cannot create a DDS subscriber for partition '" + partition + "'");
  partition_subscribers_.emplace(partition, sub);
  return sub;
}

fdds::ContentFilteredTopic* Participant::filteredTopic(fdds::Topic* topic, const std::string& name,
                                                       const std::string& expression,
                                                       const std::vector<std::string>& parameters) {
  fdds::ContentFilteredTopic* cft =
      participant_->create_contentfilteredtopic(name, topic, expression, parameters, kFilterClass);
  if (cft == nullptr) {
    throw DdsError("cannot create content filter '" + name + "' on " + topic->get_name() + ": '" + expression + "'");
  }
  return cft;
}

}  // namespace grf::dds
