<?xml version="1.0" encoding="UTF-8" ?>
<!--
  grf-swarm participant profile "grf_secure": DDS-Security (authentication PKI-DH, access
  control Permissions, encryption AES-GCM-GMAC) over UDPv4 with multicast discovery (every
  participant meets every other, as with udp.xml). Selected by run.transport: secure.
  This file names the plugins only. Each process's credentials (identity CA, its certificate
  and key, permissions CA, signed governance and its signed permissions) are added by the
  process itself from $GRF_SECURITY_DIR (grf-launch --security DIR), made by grf-security:
  the folder <dir>/<identity> (world, monitor, agent-<robot>, and for tools
  $GRF_SECURITY_IDENTITY or observer), or <dir> itself when it holds cert.pem (a robot).
  See common/dds/src/participant.cpp (applySecurity) and deploy/README.md, "Security".
-->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>grf_secure_transport</transport_id>
        <type>UDPv4</type>
        <sendBufferSize>1048576</sendBufferSize>
        <receiveBufferSize>1048576</receiveBufferSize>
      </transport_descriptor>
    </transport_descriptors>

    <participant profile_name="grf_secure">
      <rtps>
        <builtin>
          <discovery_config>
            <discoveryProtocol>SIMPLE</discoveryProtocol>
            <leaseDuration><sec>10</sec></leaseDuration>
            <leaseAnnouncement><sec>3</sec></leaseAnnouncement>
          </discovery_config>
        </builtin>
        <userTransports>
          <transport_id>grf_secure_transport</transport_id>
        </userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
        <propertiesPolicy>
          <properties>
            <!-- Authentication -->
            <property><name>dds.sec.auth.plugin</name><value>builtin.PKI-DH</value></property>
            <!-- Access control -->
            <property><name>dds.sec.access.plugin</name><value>builtin.Access-Permissions</value></property>
            <!-- Encryption -->
            <property><name>dds.sec.crypto.plugin</name><value>builtin.AES-GCM-GMAC</value></property>
          </properties>
        </propertiesPolicy>
      </rtps>
    </participant>
  </profiles>
</dds>
