<?xml version="1.0" encoding="UTF-8" ?>
<!--
  grf-swarm participant profile "grf_secure": DDS-Security (authentication PKI-DH, access
  control Permissions, encryption AES-GCM-GMAC) over UDPv4 with multicast discovery.
  Selected by run.transport: secure. A TEMPLATE: it needs certificates and signed governance
  and permissions documents, which are never committed. See README.md in this folder for how
  to make them; by default they are looked for in deploy/fastdds/certs/ (relative to the
  working directory, as file: URIs are). Every process of a secure run needs its own identity
  certificate and key; the paths below are the defaults a single-host test can share.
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
            <property><name>dds.sec.auth.builtin.PKI-DH.identity_ca</name><value>file:deploy/fastdds/certs/maincacert.pem</value></property>
            <property><name>dds.sec.auth.builtin.PKI-DH.identity_certificate</name><value>file:deploy/fastdds/certs/grfcert.pem</value></property>
            <property><name>dds.sec.auth.builtin.PKI-DH.private_key</name><value>file:deploy/fastdds/certs/grfkey.pem</value></property>
            <!-- Access control -->
            <property><name>dds.sec.access.plugin</name><value>builtin.Access-Permissions</value></property>
            <property><name>dds.sec.access.builtin.Access-Permissions.permissions_ca</name><value>file:deploy/fastdds/certs/maincacert.pem</value></property>
            <property><name>dds.sec.access.builtin.Access-Permissions.governance</name><value>file:deploy/fastdds/certs/governance.smime</value></property>
            <property><name>dds.sec.access.builtin.Access-Permissions.permissions</name><value>file:deploy/fastdds/certs/permissions.smime</value></property>
            <!-- Encryption -->
            <property><name>dds.sec.crypto.plugin</name><value>builtin.AES-GCM-GMAC</value></property>
          </properties>
        </propertiesPolicy>
      </rtps>
    </participant>
  </profiles>
</dds>
