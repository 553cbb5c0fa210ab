<?xml version="1.0" encoding="UTF-8" ?>
<!--
  grf-swarm participant profile "grf_discovery": a LAN through a Discovery Server, UDPv4
  only. Selected by run.transport: discovery. For swarms past ~100 participants or networks
  without multicast: discovery traffic grows linearly instead of with the square of the
  participants (50 idle participants: 34 packets/s instead of 2 737, shared/notes).

  The server: run /usr/bin/fast-discovery-server directly, e.g.
      fast-discovery-server -i 0 -l 127.0.0.1 -p 11811
  (not the `fastdds discovery` python wrapper, which leaves its child running on SIGINT).

  Server address: ROS_DISCOVERY_SERVER, when set, replaces the list below, with the usual
  syntax: "host:port" entries separated by ';', the position of an entry being the server id
  (";;10.0.0.5:11811" is server 2). Otherwise the server below (id 0 on 127.0.0.1:11811) is
  used; edit it here, keeping the GUID prefix of server id N: 44.53.<N in hex>.5f.45.50.52.4f.53.49.4d.41.
-->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>grf_discovery_transport</transport_id>
        <type>UDPv4</type>
        <sendBufferSize>1048576</sendBufferSize>
        <receiveBufferSize>1048576</receiveBufferSize>
      </transport_descriptor>
    </transport_descriptors>

    <participant profile_name="grf_discovery">
      <rtps>
        <builtin>
          <discovery_config>
            <discoveryProtocol>CLIENT</discoveryProtocol>
            <discoveryServersList>
              <RemoteServer prefix="44.53.00.5f.45.50.52.4f.53.49.4d.41">
                <metatrafficUnicastLocatorList>
                  <locator>
                    <udpv4>
                      <address>127.0.0.1</address>
                      <port>11811</port>
                    </udpv4>
                  </locator>
                </metatrafficUnicastLocatorList>
              </RemoteServer>
            </discoveryServersList>
            <!-- How often a client retries the server until it answers. -->
            <clientAnnouncementPeriod><sec>1</sec></clientAnnouncementPeriod>
            <leaseDuration><sec>10</sec></leaseDuration>
            <leaseAnnouncement><sec>3</sec></leaseAnnouncement>
          </discovery_config>
        </builtin>
        <userTransports>
          <transport_id>grf_discovery_transport</transport_id>
        </userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
      </rtps>
    </participant>
  </profiles>
</dds>
