<?xml version="1.0" encoding="UTF-8" ?>
<!-- Fast DDS profile for every node of the project (scripts/env.sh points FASTRTPS_DEFAULT_PROFILES_FILE here).
     A reliable sample lost on the way (seen on this machine with the 100 Hz streams and 0.9 MB images)
     is repaired after the writer's next heartbeat: 3 s by default, which stalled the lockstep for
     2.5 s in about one frame of ten. A 50 ms heartbeat bounds such a stall to ~50 ms. -->
<dds xmlns="http://www.eprosima.com">
  <profiles>
    <data_writer profile_name="corridor_fisheye_writer" is_default_profile="true">
      <times>
        <heartbeatPeriod><sec>0</sec><nanosec>50000000</nanosec></heartbeatPeriod>
      </times>
    </data_writer>
  </profiles>
</dds>
