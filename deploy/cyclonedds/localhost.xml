<?xml version="1.0" encoding="UTF-8"?>
<!--
  Cyclone DDS 0.10 configuration of the recorder (`mav record`), the counterpart of the Fast DDS profile
  mavstack_localhost in deploy/qos/mavstack_profiles.xml: loopback only, no multicast anywhere.
  Discovery is unicast SPDP to 127.0.0.1: a Peer without a port makes Cyclone send to the well-known
  discovery ports of participant indices 0..MaxAutoParticipantIndex (7400 + 250*domain + 10 + 2*index),
  which is where Fast DDS participants listen; Cyclone itself takes the first free index, a port that
  Fast DDS's initial peers (participant ids 0..31 on 127.0.0.1) probe in turn.
  The recorder passes this file to dds_create_domain (MAVSTACK_CYCLONE_CONFIG overrides the path).
-->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain Id="any">
    <General>
      <Interfaces>
        <NetworkInterface address="127.0.0.1"/>
      </Interfaces>
      <AllowMulticast>false</AllowMulticast>
    </General>
    <Internal>
      <!-- Lockstep flights run at ~10x real time: 1 MiB of socket buffer (the default) fills in a scheduling
           stall of the receive thread on a busy 2-core machine; ask for 4 MiB (capped by net.core.rmem_max). -->
      <SocketReceiveBufferSize max="4MiB"/>
    </Internal>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>31</MaxAutoParticipantIndex>
      <Peers>
        <Peer address="127.0.0.1"/>
      </Peers>
    </Discovery>
  </Domain>
</CycloneDDS>
