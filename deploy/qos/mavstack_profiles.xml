<?xml version="1.0" encoding="UTF-8"?>
<!--
  mavstack QoS profiles (Fast DDS 2.9 XML). Topics name the data_writer / data_reader profile they use in
  idl/topics.yaml; the runtime adds the deadline derived from each topic's nominal rate. Tune here the usual
  Fast DDS way; `mav topics` shows what every topic ends up with.

  Participant profiles:
    mavstack_localhost (default)  shared memory + UDPv4 on 127.0.0.1 only; discovery by unicast to
                                  127.0.0.1, no multicast anywhere, so nothing leaves this host.
    mavstack_network              opt-in for multi-host deployments: SHM + UDPv4 on every interface,
                                  standard multicast discovery.
  UDP stays enabled next to SHM: Cyclone DDS participants (the recorder) reach Fast DDS only over UDP.
-->
<profiles xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <transport_descriptors>
    <transport_descriptor>
      <transport_id>mavstack_shm</transport_id>
      <type>SHM</type>
    </transport_descriptor>
    <transport_descriptor>
      <transport_id>mavstack_udp_loopback</transport_id>
      <type>UDPv4</type>
      <interfaceWhiteList>
        <address>127.0.0.1</address>
      </interfaceWhiteList>
      <!-- Discovery probes participant ids 0..31 on 127.0.0.1: room for 32 processes per domain. -->
      <maxInitialPeersRange>32</maxInitialPeersRange>
    </transport_descriptor>
    <transport_descriptor>
      <transport_id>mavstack_udp_any</transport_id>
      <type>UDPv4</type>
    </transport_descriptor>
  </transport_descriptors>

  <participant profile_name="mavstack_localhost" is_default_profile="true">
    <rtps>
      <name>mavstack</name>
      <builtin>
        <discovery_config>
          <leaseDuration><sec>3</sec></leaseDuration>
          <leaseAnnouncement><sec>1</sec></leaseAnnouncement>
          <initialAnnouncements>
            <count>10</count>
            <period><nanosec>50000000</nanosec></period>
          </initialAnnouncements>
        </discovery_config>
        <!-- A unicast metatraffic list replaces the default multicast + unicast discovery locators. -->
        <metatrafficUnicastLocatorList>
          <locator><udpv4><address>127.0.0.1</address></udpv4></locator>
        </metatrafficUnicastLocatorList>
        <initialPeersList>
          <locator><udpv4><address>127.0.0.1</address></udpv4></locator>
        </initialPeersList>
      </builtin>
      <userTransports>
        <transport_id>mavstack_shm</transport_id>
        <transport_id>mavstack_udp_loopback</transport_id>
      </userTransports>
      <useBuiltinTransports>false</useBuiltinTransports>
    </rtps>
  </participant>

  <participant profile_name="mavstack_network">
    <rtps>
      <name>mavstack</name>
      <builtin>
        <discovery_config>
          <leaseDuration><sec>3</sec></leaseDuration>
          <leaseAnnouncement><sec>1</sec></leaseAnnouncement>
          <initialAnnouncements>
            <count>10</count>
            <period><nanosec>50000000</nanosec></period>
          </initialAnnouncements>
        </discovery_config>
      </builtin>
      <userTransports>
        <transport_id>mavstack_shm</transport_id>
        <transport_id>mavstack_udp_any</transport_id>
      </userTransports>
      <useBuiltinTransports>false</useBuiltinTransports>
    </rtps>
  </participant>

  <!-- 1 kHz control path: newest sample only, never block the loop on a retransmission. -->
  <data_writer profile_name="control">
    <topic><historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos></topic>
    <qos>
      <reliability><kind>BEST_EFFORT</kind></reliability>
      <durability><kind>VOLATILE</kind></durability>
    </qos>
    <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
  </data_writer>
  <data_reader profile_name="control">
    <topic><historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos></topic>
    <qos>
      <reliability><kind>BEST_EFFORT</kind></reliability>
      <durability><kind>VOLATILE</kind></durability>
    </qos>
    <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
  </data_reader>

  <!-- Low-rate sensors (pose at 20 Hz): best effort, a few samples of slack for a slow reader. -->
  <data_writer profile_name="sensor">
    <topic><historyQos><kind>KEEP_LAST</kind><depth>4</depth></historyQos></topic>
    <qos>
      <reliability><kind>BEST_EFFORT</kind></reliability>
      <durability><kind>VOLATILE</kind></durability>
    </qos>
    <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
  </data_writer>
  <data_reader profile_name="sensor">
    <topic><historyQos><kind>KEEP_LAST</kind><depth>4</depth></historyQos></topic>
    <qos>
      <reliability><kind>BEST_EFFORT</kind></reliability>
      <durability><kind>VOLATILE</kind></durability>
    </qos>
    <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
  </data_reader>

  <!-- Telemetry for evaluation and recording (ground truth): best effort, but deep enough that a
       descheduled reader (scenario runner, recorder) does not have samples overwritten: 1 s at 1 kHz,
       ~100 ms of a lockstep flight at ~10x real time (with depth 64, mav fly lost up to 9 % of a
       composed lockstep flight's ground truth on a busy 2-core machine). -->
  <data_writer profile_name="telemetry">
    <topic><historyQos><kind>KEEP_LAST</kind><depth>1000</depth></historyQos></topic>
    <qos>
      <reliability><kind>BEST_EFFORT</kind></reliability>
      <durability><kind>VOLATILE</kind></durability>
    </qos>
    <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
  </data_writer>
  <data_reader profile_name="telemetry">
    <topic><historyQos><kind>KEEP_LAST</kind><depth>1000</depth></historyQos></topic>
    <qos>
      <reliability><kind>BEST_EFFORT</kind></reliability>
      <durability><kind>VOLATILE</kind></durability>
    </qos>
    <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
  </data_reader>

  <!-- Latched state (active trajectory, failed rotors): a late joiner gets the last sample. -->
  <data_writer profile_name="latched">
    <topic><historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos></topic>
    <qos>
      <reliability><kind>RELIABLE</kind></reliability>
      <durability><kind>TRANSIENT_LOCAL</kind></durability>
    </qos>
    <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
  </data_writer>
  <data_reader profile_name="latched">
    <topic><historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos></topic>
    <qos>
      <reliability><kind>RELIABLE</kind></reliability>
      <durability><kind>TRANSIENT_LOCAL</kind></durability>
    </qos>
    <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
  </data_reader>

  <!-- Requests and replies: every one delivered, none replayed to a late joiner. -->
  <data_writer profile_name="request">
    <topic><historyQos><kind>KEEP_LAST</kind><depth>32</depth></historyQos></topic>
    <qos>
      <reliability><kind>RELIABLE</kind></reliability>
      <durability><kind>VOLATILE</kind></durability>
    </qos>
    <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
  </data_writer>
  <data_reader profile_name="request">
    <topic><historyQos><kind>KEEP_LAST</kind><depth>32</depth></historyQos></topic>
    <qos>
      <reliability><kind>RELIABLE</kind></reliability>
      <durability><kind>VOLATILE</kind></durability>
    </qos>
    <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
  </data_reader>

  <!-- Replies: reliable and kept (transient local), so that a reply written before the service's writer
       has discovered the requester's reader still reaches it once it has; requesters match by request_id. -->
  <data_writer profile_name="reply">
    <topic><historyQos><kind>KEEP_LAST</kind><depth>32</depth></historyQos></topic>
    <qos>
      <reliability><kind>RELIABLE</kind></reliability>
      <durability><kind>TRANSIENT_LOCAL</kind></durability>
    </qos>
    <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
  </data_writer>
  <data_reader profile_name="reply">
    <topic><historyQos><kind>KEEP_LAST</kind><depth>32</depth></historyQos></topic>
    <qos>
      <reliability><kind>RELIABLE</kind></reliability>
      <durability><kind>TRANSIENT_LOCAL</kind></durability>
    </qos>
    <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
  </data_reader>

  <!-- Component status / heartbeat. -->
  <data_writer profile_name="status">
    <topic><historyQos><kind>KEEP_LAST</kind><depth>8</depth></historyQos></topic>
    <qos>
      <reliability><kind>RELIABLE</kind></reliability>
      <durability><kind>VOLATILE</kind></durability>
    </qos>
    <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
  </data_writer>
  <data_reader profile_name="status">
    <topic><historyQos><kind>KEEP_LAST</kind><depth>8</depth></historyQos></topic>
    <qos>
      <reliability><kind>RELIABLE</kind></reliability>
      <durability><kind>VOLATILE</kind></durability>
    </qos>
    <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
  </data_reader>
</profiles>
