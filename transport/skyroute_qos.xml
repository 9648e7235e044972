<?xml version="1.0" encoding="UTF-8" ?>
<!-- skyroute's QoS, in one place: every writer and reader of every process is created
     from one of these profiles by name (transport/dds_node.h). -->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <!-- The transports of every participant: Fast DDS's own two (shared memory on one
         host, UDPv4 between hosts), the shared memory's queues larger. A port holds 512
         messages by default; a fleet's channel writes a link per airborne UAV each sample,
         and past about 250 UAVs a reader's port overflowed: the messages it dropped were
         repaired by heartbeats and NACKs, the repairs overflowed it again, and a flight of
         300 UAVs that takes 20 s did not end in 10 minutes (1,000 ran out of memory).
         8,192 messages and an 8 MB segment a participant (512 kB by default) hold a sample
         of 8,000 UAVs' links. -->
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>skyroute_shm</transport_id>
        <type>SHM</type>
        <segment_size>8388608</segment_size>
        <port_queue_capacity>8192</port_queue_capacity>
      </transport_descriptor>
      <transport_descriptor>
        <transport_id>skyroute_udp</transport_id>
        <type>UDPv4</type>
      </transport_descriptor>
    </transport_descriptors>
    <!-- A participant silent for 3 s is dropped by its peers, so the launcher can name a
         hung, stopped or cut-off process quickly (Fast DDS's default is 20 s). -->
    <participant profile_name="skyroute_participant" is_default_profile="true">
      <rtps>
        <name>skyroute</name>
        <userTransports>
          <transport_id>skyroute_shm</transport_id>
          <transport_id>skyroute_udp</transport_id>
        </userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
        <builtin>
          <discovery_config>
            <leaseDuration><sec>3</sec></leaseDuration>
            <leaseAnnouncement><sec>0</sec><nanosec>500000000</nanosec></leaseAnnouncement>
          </discovery_config>
        </builtin>
      </rtps>
    </participant>

    <!-- The lockstep cycle (action, link_query, link_report, observation): delivered
         reliably, nothing kept for late joiners. -->
    <data_writer profile_name="lockstep">
      <!-- Keep-all: a sample leaves the writer's history only once every reader has
           acknowledged it, so a recorder lagging many ticks behind still gets all. -->
      <topic>
        <historyQos><kind>KEEP_ALL</kind></historyQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <publishMode><kind>SYNCHRONOUS</kind></publishMode>
        <!-- No heartbeat sent with the samples themselves (Fast DDS adds one to a sample
             as its send buffer's worth of data goes out, each fragment of a 1,024-slot
             batch included): each was answered by an acknowledgement, and each woke a
             receive thread on both sides. The periodic heartbeat below (5 ms while a
             sample is unacknowledged) still finds a loss within 5 ms, as it found a lost
             sample's last message before (the next sample never comes). Measured: the demo's
             launch 9.55-9.72 s -> 8.77-8.80 s, a 1,024 batch 252 -> 208 us. -->
        <disable_heartbeat_piggyback>true</disable_heartbeat_piggyback>
      </qos>
      <!-- A lost sample stops the lockstep until it is repaired, and a reader learns of
           the loss only from the writer's next heartbeat (the next sample never comes:
           the peer waits for this one). Fast DDS's 3 s period made each loss cost 1.6 -
           2.4 s (5 % loss: 52 times the clean run). A heartbeat every 5 ms while a
           sample is not yet acknowledged (a reader acknowledges only in answer to a
           heartbeat, so each sample costs one; none is sent once every reader has
           acked), a NACK answered at once and a heartbeat answered at once bring a
           repair to about 5 ms plus a round trip. At 20 ms, 5 % loss both ways took
           2.33 times the clean run, at 5 ms see docs/benchmarks.md. -->
      <times>
        <heartbeatPeriod><sec>0</sec><nanosec>5000000</nanosec></heartbeatPeriod>
        <nackResponseDelay><sec>0</sec><nanosec>0</nanosec></nackResponseDelay>
        <nackSupressionDuration><sec>0</sec><nanosec>0</nanosec></nackSupressionDuration>
      </times>
      <historyMemoryPolicy>DYNAMIC_REUSABLE</historyMemoryPolicy>
    </data_writer>
    <data_reader profile_name="lockstep">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>16</depth></historyQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
      </qos>
      <!-- A heartbeat that shows a gap is answered with a NACK at once (5 ms default). -->
      <times>
        <heartbeatResponseDelay><sec>0</sec><nanosec>0</nanosec></heartbeatResponseDelay>
      </times>
      <historyMemoryPolicy>DYNAMIC_REUSABLE</historyMemoryPolicy>
    </data_reader>

    <!-- The fleet's keyed lockstep topics (fleet_state, fleet_link): as lockstep, with
         one DDS instance per UAV, and as many instances as the fleet has UAVs (Fast DDS
         keeps 10 by default; 0 is no limit). -->
    <data_writer profile_name="fleet_lockstep">
      <topic>
        <historyQos><kind>KEEP_ALL</kind></historyQos>
        <resourceLimitsQos>
          <!-- At most this many samples not yet acknowledged by every reader: a write
               past them waits (ProcessNode::send), so a reader that falls behind (the
               launcher taking a fleet's links) slows the flight instead of letting the
               writer run ahead. Unbounded, a thousand UAVs' flight went 163 s one day
               and 291 s the next: past the allocated room Fast DDS grows its per-reader
               list of unacknowledged samples one entry at a time (copying it whole), and
               the lagging reader's history is scanned at each arrival, so once behind
               it fell further behind. -->
          <max_samples>16384</max_samples>
          <!-- Finite, as Fast DDS requires beside a finite max_samples: a million UAVs. -->
          <max_instances>1048576</max_instances>
          <max_samples_per_instance>16384</max_samples_per_instance>
          <allocated_samples>16384</allocated_samples>
        </resourceLimitsQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <publishMode><kind>SYNCHRONOUS</kind></publishMode>
      </qos>
      <times>
        <heartbeatPeriod><sec>0</sec><nanosec>5000000</nanosec></heartbeatPeriod>
        <nackResponseDelay><sec>0</sec><nanosec>0</nanosec></nackResponseDelay>
        <nackSupressionDuration><sec>0</sec><nanosec>0</nanosec></nackSupressionDuration>
      </times>
      <historyMemoryPolicy>DYNAMIC_REUSABLE</historyMemoryPolicy>
    </data_writer>
    <data_reader profile_name="fleet_lockstep">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>16</depth></historyQos>
        <resourceLimitsQos>
          <max_samples>0</max_samples>
          <max_instances>0</max_instances>
          <max_samples_per_instance>0</max_samples_per_instance>
        </resourceLimitsQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
      </qos>
      <times>
        <heartbeatResponseDelay><sec>0</sec><nanosec>0</nanosec></heartbeatResponseDelay>
      </times>
      <historyMemoryPolicy>DYNAMIC_REUSABLE</historyMemoryPolicy>
    </data_reader>
    <!-- The launcher's readers of a fleet's samples: every one kept until it is taken. -->
    <data_reader profile_name="fleet_records">
      <topic>
        <historyQos><kind>KEEP_ALL</kind></historyQos>
        <resourceLimitsQos>
          <max_samples>0</max_samples>
          <max_instances>0</max_instances>
          <max_samples_per_instance>0</max_samples_per_instance>
        </resourceLimitsQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
      </qos>
      <historyMemoryPolicy>DYNAMIC_REUSABLE</historyMemoryPolicy>
    </data_reader>

    <!-- State a late joiner must still get: scenario, radio_map. The last sample is
         kept and sent to every reader that matches later. -->
    <data_writer profile_name="latched">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <publishMode><kind>ASYNCHRONOUS</kind></publishMode>
      </qos>
      <historyMemoryPolicy>DYNAMIC_REUSABLE</historyMemoryPolicy>
    </data_writer>
    <data_reader profile_name="latched">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
      </qos>
      <historyMemoryPolicy>DYNAMIC_REUSABLE</historyMemoryPolicy>
    </data_reader>

    <!-- Records of the run (episode_stats, policy, control): every sample, kept for
         late joiners, large samples sent asynchronously. -->
    <data_writer profile_name="records">
      <topic>
        <historyQos><kind>KEEP_ALL</kind></historyQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <publishMode><kind>ASYNCHRONOUS</kind></publishMode>
      </qos>
      <historyMemoryPolicy>DYNAMIC_REUSABLE</historyMemoryPolicy>
    </data_writer>
    <data_reader profile_name="records">
      <topic>
        <historyQos><kind>KEEP_ALL</kind></historyQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
      </qos>
      <historyMemoryPolicy>DYNAMIC_REUSABLE</historyMemoryPolicy>
    </data_reader>

    <!-- Federated training's exchange (model_update, fleet_model): reliable and
         transient-local, so an endpoint matched late still gets the round in flight.
         A writer has at most one unacknowledged round (a learner's next update waits
         for the fleet model of this one, the aggregator's next waits for every
         learner's next update), so keeping the last 2 never drops one; readers keep
         all until taken. Asynchronous: a whole table is megabytes. -->
    <data_writer profile_name="federation">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>2</depth></historyQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <publishMode><kind>ASYNCHRONOUS</kind></publishMode>
      </qos>
      <times>
        <heartbeatPeriod><sec>0</sec><nanosec>5000000</nanosec></heartbeatPeriod>
        <nackResponseDelay><sec>0</sec><nanosec>0</nanosec></nackResponseDelay>
        <nackSupressionDuration><sec>0</sec><nanosec>0</nanosec></nackSupressionDuration>
      </times>
      <historyMemoryPolicy>DYNAMIC_REUSABLE</historyMemoryPolicy>
    </data_writer>
    <data_reader profile_name="federation">
      <topic>
        <historyQos><kind>KEEP_ALL</kind></historyQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
      </qos>
      <times>
        <heartbeatResponseDelay><sec>0</sec><nanosec>0</nanosec></heartbeatResponseDelay>
      </times>
      <historyMemoryPolicy>DYNAMIC_REUSABLE</historyMemoryPolicy>
    </data_reader>

    <!-- Heartbeats to the launcher: the newest one counts, a lost one is replaced half
         a second later, so nothing is resent or kept. -->
    <data_writer profile_name="heartbeat">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
      </topic>
      <qos>
        <reliability><kind>BEST_EFFORT</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
      </qos>
    </data_writer>
    <data_reader profile_name="heartbeat">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>64</depth></historyQos>
      </topic>
      <qos>
        <reliability><kind>BEST_EFFORT</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
      </qos>
    </data_reader>

    <!-- The recorder's readers: every sample, never dropped (a slow recorder slows the
         run down rather than lose anything); the durability follows the writer's. -->
    <data_reader profile_name="record_volatile">
      <topic>
        <historyQos><kind>KEEP_ALL</kind></historyQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
      </qos>
      <historyMemoryPolicy>DYNAMIC_REUSABLE</historyMemoryPolicy>
    </data_reader>
    <!-- A keyed topic's (a fleet's UAVs): every instance (Fast DDS keeps 10 by default, and
         unlimited instances need unlimited samples). -->
    <data_reader profile_name="record_keyed">
      <topic>
        <historyQos><kind>KEEP_ALL</kind></historyQos>
        <resourceLimitsQos>
          <max_samples>0</max_samples>
          <max_instances>0</max_instances>
          <max_samples_per_instance>0</max_samples_per_instance>
        </resourceLimitsQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
      </qos>
      <historyMemoryPolicy>DYNAMIC_REUSABLE</historyMemoryPolicy>
    </data_reader>
    <data_reader profile_name="record_transient_local">
      <topic>
        <historyQos><kind>KEEP_ALL</kind></historyQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
      </qos>
      <historyMemoryPolicy>DYNAMIC_REUSABLE</historyMemoryPolicy>
    </data_reader>
  </profiles>
</dds>
