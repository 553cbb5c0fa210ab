<?xml version="1.0" encoding="UTF-8" ?>
<!--
  grf-swarm participant profile "grf_star": the default transport (run.transport: star), for
  any swarm size on one host or a LAN. UDPv4 only, simple discovery without multicast: the
  metatraffic locator is unicast at the port of the participant's fixed id. The world and the
  monitor have one participant per block of 64 robots, and an agent announces itself to its
  block's two only (at $GRF_WORLD_HOST, default 127.0.0.1; the initial peers are set in
  common/dds/src/participant.cpp, applyStarPeers; the participants in hubs.hpp), so agents
  never discover each other and discovery grows with the swarm, not its square.
  Builtin transports are off (no shared memory: deploy/fastdds/README.md says why). Every
  process of a run must use the same profile. Not for peer mode, where agents must meet.
-->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>grf_star_transport</transport_id>
        <type>UDPv4</type>
        <!-- Large enough socket buffers for a step's burst of Sensing samples. -->
        <sendBufferSize>1048576</sendBufferSize>
        <receiveBufferSize>1048576</receiveBufferSize>
        <!-- <interfaceWhiteList><address>192.168.1.10</address></interfaceWhiteList> -->
      </transport_descriptor>
    </transport_descriptors>

    <participant profile_name="grf_star">
      <rtps>
        <builtin>
          <discovery_config>
            <discoveryProtocol>SIMPLE</discoveryProtocol>
            <leaseDuration><sec>10</sec></leaseDuration>
            <leaseAnnouncement><sec>3</sec></leaseAnnouncement>
          </discovery_config>
        </builtin>
        <userTransports>
          <transport_id>grf_star_transport</transport_id>
        </userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
      </rtps>
    </participant>
  </profiles>
</dds>
