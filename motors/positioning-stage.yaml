# yaml-language-server: $schema=../schema/motor.schema.json
name: Linear positioning stage
description: Horizontal stage, spring-preloaded carriage on a steel rod; travels both ways
rod_mass: 3.2 g
slider_mass: 12 g            # the carriage with its payload
stroke: 15 um                # x_R,max of the piezo stack
contact_force: 3 N           # F_M, the spring preload
friction:
  dynamic: 0.18
  static: 0.22
drive:
  stick_slip_kappa: 0.8
  slip_slip_kappa: 3.0
actuator:
  max_frequency: 10 kHz
  max_acceleration: 500 m/s^2
requirements:
  min_velocity: 25 mm/s
  max_startup_time: 2 ms     # continuous slip-slip, the fastest mode, needs 3.9 ms
  max_step: 25 um
  direction: both
