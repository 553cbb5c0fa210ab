<?xml version="1.0" encoding="UTF-8" ?>
<!--
  The Discovery Server of run.transport: discovery, as grf-launch starts it:
      fast-discovery-server -i 0 -l 127.0.0.1 -p PORT -x discovery-server.xml
  (-i, -l and -p override the id and locator below). What this profile adds to the tool's
  defaults is UDP socket buffers large enough for a swarm's discovery burst: with the default
  212 KB receive buffer, 300 clients starting together overflowed the server's socket
  (RcvbufErrors in /proc/net/snmp) and discovery stalled at 122 of 300 agents (measured).
  The kernel caps the buffers at net.core.rmem_max / wmem_max.
-->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>grf_discovery_server_transport</transport_id>
        <type>UDPv4</type>
        <sendBufferSize>4194304</sendBufferSize>
        <receiveBufferSize>4194304</receiveBufferSize>
      </transport_descriptor>
    </transport_descriptors>

    <participant profile_name="grf_discovery_server" is_default_profile="true">
      <rtps>
        <prefix>44.53.00.5f.45.50.52.4f.53.49.4d.41</prefix>
        <builtin>
          <discovery_config>
            <discoveryProtocol>SERVER</discoveryProtocol>
            <leaseDuration><sec>10</sec></leaseDuration>
            <leaseAnnouncement><sec>3</sec></leaseAnnouncement>
          </discovery_config>
          <metatrafficUnicastLocatorList>
            <locator>
              <udpv4>
                <address>127.0.0.1</address>
                <port>11811</port>
              </udpv4>
            </locator>
          </metatrafficUnicastLocatorList>
        </builtin>
        <userTransports>
          <transport_id>grf_discovery_server_transport</transport_id>
        </userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
      </rtps>
    </participant>
  </profiles>
</dds>
