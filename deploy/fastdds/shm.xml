<?xml version="1.0" encoding="UTF-8" ?>
<!--
  grf-swarm participant profile "grf_shm": one host, shared memory only (the default).
  Selected by run.transport: shm. Discovery is the standard simple discovery, carried over
  shared-memory ports; no UDP socket is opened. Builtin transports are off: the default
  UDPv4 + SHM pair sends same-host data over both (shared/notes/fastdds-2.9.md).
  Topic QoS is not here: it lives in common/dds/src/qos.cpp (it depends on the swarm size).
-->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>grf_shm_transport</transport_id>
        <type>SHM</type>
        <!-- Each participant owns one segment; a sender copies a message into its own segment
             once for all its receivers, who map it. 256 KiB holds a full-size WorldInfo (~84 KB)
             plus a step's Sensing samples of a 50-robot swarm. Every process maps (and touches)
             the segments of those it hears from: at 1 MiB a 50-agent swarm cost each agent
             ~1 MB more RSS (29.6 MB measured, against 28.5 MB at 256 KiB). -->
        <segment_size>262144</segment_size>
        <!-- Messages queued per receiving port: the world receives one command and one
             acknowledgement per robot per step. -->
        <port_queue_capacity>1024</port_queue_capacity>
      </transport_descriptor>
    </transport_descriptors>

    <participant profile_name="grf_shm">
      <rtps>
        <builtin>
          <discovery_config>
            <discoveryProtocol>SIMPLE</discoveryProtocol>
            <!-- A crashed process is forgotten after 10 s (agent death is detected sooner by
                 the grf/status liveliness lease and the command deadline/timeout). -->
            <leaseDuration><sec>10</sec></leaseDuration>
            <leaseAnnouncement><sec>3</sec></leaseAnnouncement>
          </discovery_config>
        </builtin>
        <userTransports>
          <transport_id>grf_shm_transport</transport_id>
        </userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
      </rtps>
    </participant>
  </profiles>
</dds>
