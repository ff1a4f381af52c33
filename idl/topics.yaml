# Every mavstack topic, once. The runtime compiles this file in: a writer or reader names a topic by its
# key here and gets its DDS name, type and QoS from this table, so two sides can never disagree.
#   dds_name:         the DDS topic name
#   type:             IDL type (idl/mavstack/msg/*.idl)
#   qos:              data_writer / data_reader profile in deploy/qos/mavstack_profiles.xml
#   rate_hz:          nominal publication rate (0: event-driven, no deadline)
#   deadline_periods: the deadline is this many nominal periods (omitted: none); the runtime counts misses
#                     itself (DeadlineMonitor), it is not set as DDS QoS
#   from, to:         who writes and who reads it (documentation, shown by `mav topics`)
topics:
  imu:
    dds_name: mavstack/imu
    type: mavstack::msg::ImuSample
    qos: control
    rate_hz: 1000
    deadline_periods: 20
    from: plant (or IMU driver)
    to: estimator, rate loop, sysid
  pose:
    dds_name: mavstack/pose
    type: mavstack::msg::PoseMeasurement
    qos: sensor
    rate_hz: 20
    deadline_periods: 5
    from: plant (or motion capture / vision)
    to: estimator
  rotor_speeds:
    dds_name: mavstack/rotor_speeds
    type: mavstack::msg::RotorSpeeds
    qos: control
    rate_hz: 1000
    deadline_periods: 20
    from: plant (or motor controllers)
    to: sysid
  ground_truth:
    dds_name: mavstack/ground_truth
    type: mavstack::msg::GroundTruth
    qos: telemetry
    rate_hz: 1000
    from: plant
    to: recorder, scenario runner (evaluation only)
  vehicle_state:
    dds_name: mavstack/vehicle_state
    type: mavstack::msg::VehicleState
    qos: control
    rate_hz: 1000
    deadline_periods: 20
    from: estimator
    to: position controller, rate loop
  vehicle_state_decimated:
    dds_name: mavstack/vehicle_state/decimated
    type: mavstack::msg::VehicleState
    qos: sensor
    rate_hz: 50
    deadline_periods: 5
    from: estimator (the first state of each 20 ms of its stamps)
    to: trajectory service, ground stations
  rate_thrust_command:
    dds_name: mavstack/rate_thrust_command
    type: mavstack::msg::RateThrustCommand
    qos: control
    rate_hz: 1000
    deadline_periods: 20
    from: position controller
    to: rate loop
  controller_reference:
    dds_name: mavstack/controller_reference
    type: mavstack::msg::ControllerReference
    qos: control
    rate_hz: 1000
    from: position controller
    to: recorder, report (evaluation only)
  angular_accel_thrust:
    dds_name: mavstack/angular_accel_thrust
    type: mavstack::msg::AngularAccelThrust
    qos: control
    rate_hz: 1000
    deadline_periods: 20
    from: rate loop
    to: allocator
  rotor_command:
    dds_name: mavstack/rotor_command
    type: mavstack::msg::RotorCommand
    qos: control
    rate_hz: 1000
    deadline_periods: 20
    from: allocator
    to: plant (or motor drivers)
  rotor_failures:
    dds_name: mavstack/rotor_failures
    type: mavstack::msg::RotorFailureSet
    qos: latched
    rate_hz: 0
    from: fault detector, operator
    to: allocator
  trajectory:
    dds_name: mavstack/trajectory
    type: mavstack::msg::Trajectory
    qos: latched
    rate_hz: 0
    from: trajectory service
    to: position controller
  trajectory_request:
    dds_name: mavstack/trajectory_request
    type: mavstack::msg::TrajectoryRequest
    qos: request
    rate_hz: 0
    from: ground station, scenario runner
    to: trajectory service
  trajectory_reply:
    dds_name: mavstack/trajectory_reply
    type: mavstack::msg::TrajectoryReply
    qos: reply
    rate_hz: 0
    from: trajectory service
    to: ground station, scenario runner
  status:
    dds_name: mavstack/status
    type: mavstack::msg::ComponentStatus
    qos: status
    rate_hz: 2
    from: every component
    to: launcher, ground station, recorder
  flight_phase:
    dds_name: mavstack/flight_phase
    type: mavstack::msg::FlightPhase
    qos: reply
    rate_hz: 0
    from: scenario runner (mav fly)
    to: recorder, report
  reset_request:
    dds_name: mavstack/reset_request
    type: mavstack::msg::ResetRequest
    qos: request
    rate_hz: 0
    from: operator, ground station
    to: estimator
