<?xml version="1.0" encoding="UTF-8" ?>
<!--
  grf-swarm participant profile "grf_udp": a LAN, UDPv4 only, simple discovery over
  multicast (239.255.0.1, the standard port mapping of the domain). Selected by
  run.transport: udp. Builtin transports are off, so no shared memory is used even between
  processes of the same host (shared-memory-only and UDP-only participants never meet:
  every process of a run must use the same profile).
  Past ~100 participants, or on networks without multicast, use discovery.xml instead.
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
