# yaml-language-server: $schema=../schema/motor.schema.json
name: Vertical sample lift
description: Sample holder on a vertical rod, lifted and lowered in continuous slip-slip
rod_mass: 4 g
slider_mass: 6 g             # holder and sample
stroke: 30 um
contact_force: 2 N           # F_M, magnetic preload
friction:
  dynamic: 0.15
  static: 0.18
orientation: 90 deg          # vertical: the positive direction is up
drive:
  stick_slip_kappa: 1.0
  slip_slip_kappa: 2.5
actuator:
  max_frequency: 2 kHz
  max_acceleration: 250 m/s^2
requirements:
  min_velocity: 40 mm/s
  min_smoothness: 2.5
  mode: continuous-slip-slip
  direction: both            # up is the slower direction: 43 mm/s
