# The plant alone, on the wall clock at 1 kHz with the latest rotor command; overruns are counted.
process:
  name: plant
components:
  - name: plant
    type: plant
    config:
      vehicle: ../vehicles/firefly.yaml
      sim_file: ../sim/default.yaml
      mode: realtime
      duration_s: 0
      wait_for_readers: 0                # real time does not wait for anybody
