# The plant alone, on the wall clock at 1 kHz with the latest rotor command; overruns are counted.
process:
  name: plant
  clock: realtime             # the plant on the wall clock; every component reads it
components:
  - name: plant
    type: plant
    config:
      vehicle: ../vehicles/firefly.yaml
      sim_file: ../sim/default.yaml
      duration_s: 0
      wait_for_readers: 0                # real time does not wait for anybody
