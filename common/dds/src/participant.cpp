#include "grf/dds/participant.hpp"

#include "GrfTypesTypeObject.h"
#include "grf/dds/content_filter.hpp"

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/rtps/attributes/ServerAttributes.h>
#include <fastdds/rtps/common/Locator.h>
#include <fastrtps/utils/IPLocator.h>

#include <spdlog/spdlog.h>

#include <cstdlib>
#include <mutex>
#include <set>
#include <system_error>

#ifndef GRF_FASTDDS_PROFILES_DIR
#error "GRF_FASTDDS_PROFILES_DIR must be defined by the build (common/dds/CMakeLists.txt)"
#endif

namespace grf::dds {

namespace fdds = eprosima::fastdds::dds;
using eprosima::fastrtps::types::ReturnCode_t;

std::filesystem::path profileDirectory() {
  const char* env = std::getenv("GRF_FASTDDS_PROFILES");
  const bool from_env = env != nullptr && *env != '\0';
  const std::filesystem::path dir = from_env ? std::filesystem::path(env) : std::filesystem::path(GRF_FASTDDS_PROFILES_DIR);
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec)) {
    throw DdsError("Fast DDS profile directory '" + dir.string() + "' does not exist (" +
                   (from_env ? "from GRF_FASTDDS_PROFILES" : "compiled in; set GRF_FASTDDS_PROFILES to the deploy/fastdds directory") +
                   ")");
  }
  return dir;
}

std::filesystem::path profileFile(const std::string& transport) {
  const std::filesystem::path file = profileDirectory() / (transport + ".xml");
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

std::int32_t participantIdFor(Role role, std::uint32_t robot, std::uint32_t domain) {
  // RTPS well-known ports (the default PortParameters): user unicast of participant id p in
  // domain d is 7400 + 250 d + 11 + 2 p, which must be a port number. Ids past 119 use ports of
  // the next domains' ranges: see participant.hpp.
  const std::uint64_t base = 7400ull + 250ull * domain + 11ull;
  const std::uint64_t id = role == Role::World ? 0 : role == Role::Monitor ? 1 : role == Role::Tool ? 2 : 3ull + robot;
  if (base + 2 * id > 65535) {
    throw DdsError("no RTPS participant id for " + std::string(role == Role::Agent ? "robot " + std::to_string(robot) : "this process") +
                   " in domain " + std::to_string(domain) + ": its ports would pass 65535 (use a smaller run.domain)");
  }
  return static_cast<std::int32_t>(id);
}

std::uint32_t domainSpan(std::uint32_t robots) {
  // The highest id is 3 + (robots - 1); its user port offset is 11 + 2 id, within 250 per domain.
  const std::uint64_t last_offset = 11ull + 2ull * (2ull + robots);
  return static_cast<std::uint32_t>(last_offset / 250 + 1);
}

namespace {

std::uint32_t metatrafficUnicastPort(std::uint32_t domain, std::int32_t participant_id) {
  return 7400u + 250u * domain + 10u + 2u * static_cast<std::uint32_t>(participant_id);
}

// run.transport "star": whom this participant sends its participant announcements to. The
// world keeps the default (the domain's multicast group, and everyone who announced to it);
// the monitor tells the world; agents and tools tell the world and the monitor. An agent thus
// discovers only those two: discovery costs O(N), not O(N^2), and no server is needed.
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
  if (options.role == Role::World) {
    // Nobody to call: the others call the world, which answers each of them.
    builtin.initialPeersList.clear();
    Locator_t self = own;
    IPLocator::setIPv4(self, "127.0.0.1");
    builtin.initialPeersList.push_back(self);
    return;
  }
  const char* env = std::getenv("GRF_WORLD_HOST");
  const std::string host = env != nullptr && *env != '\0' ? env : "127.0.0.1";
  eprosima::fastrtps::rtps::Locator_t probe;
  if (!eprosima::fastrtps::rtps::IPLocator::setIPv4(probe, host) || eprosima::fastrtps::rtps::IPLocator::isAny(probe)) {
    throw DdsError("GRF_WORLD_HOST='" + host + "' is not an IPv4 address of the world's host");
  }
  auto& peers = qos.wire_protocol().builtin.initialPeersList;
  peers.clear();
  const std::vector<Role> targets =
      options.role == Role::Monitor ? std::vector<Role>{Role::World} : std::vector<Role>{Role::World, Role::Monitor};
  for (Role r : targets) {
    eprosima::fastrtps::rtps::Locator_t loc;
    loc.kind = LOCATOR_KIND_UDPv4;
    eprosima::fastrtps::rtps::IPLocator::setIPv4(loc, host);
    loc.port = metatrafficUnicastPort(options.domain, participantIdFor(r, 0, options.domain));
    peers.push_back(loc);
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
  if (options.transport == "star") applyStarPeers(qos, options);
  if (options.transport == "discovery") {
    const char* env = std::getenv("ROS_DISCOVERY_SERVER");
    if (applyDiscoveryServerEnv(qos, env)) {
      spdlog::debug("discovery servers from ROS_DISCOVERY_SERVER={}", env);
    }
  }
  participant_ = factory->create_participant(options.domain, qos);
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
  const std::string type_name = type.get_type_name();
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
